"""`bench slurm`: a Slurm job-array script, one array task per chunk of chains."""
import os

from .atomic import write_atomic
from . import tasks as T


def write_script(sweep, jobdir, solver, data_dir, n_tasks, partition=None, time_min=None, mem_mb=None,
                 max_parallel=None, extra=(), refs=None):
    T.freeze(sweep, jobdir, n_tasks, solver, data_dir, "slurm", refs)
    jobdir = os.path.abspath(jobdir)
    limit = max(float(c.setting.params["time_limit"]) for c in sweep.chains) if sweep.chains else 60
    if time_min is None:
        # every run of the task's chains at its limit, plus a margin; the cluster may cut it
        runs = max(sum(len(c.levels) * len(c.scens) for c in T.chains_of_task(sweep, i, n_tasks))
                   for i in range(n_tasks))
        time_min = int(runs * (limit + 10) / 60) + 5
    array = f"0-{n_tasks - 1}" + (f"%{max_parallel}" if max_parallel else "")
    lines = ["#!/bin/bash",
             f"#SBATCH --job-name=bench-{sweep.name}",
             f"#SBATCH --array={array}",
             f"#SBATCH --output={jobdir}/logs/task-%a.out",
             "#SBATCH --ntasks=1",
             "#SBATCH --cpus-per-task=1",
             f"#SBATCH --time={time_min}"]
    if partition:
        lines.append(f"#SBATCH --partition={partition}")
    if mem_mb:
        lines.append(f"#SBATCH --mem={int(mem_mb)}")
    lines += [f"#SBATCH {e}" for e in extra]
    lines += ["# One array task runs its share of the sweep's chains and appends to its own CSV;",
              "# a requeued or resubmitted task resumes where it stopped. Merge with `bench collect`.",
              "set -euo pipefail",
              "exec " + T.task_command(jobdir, '"$SLURM_ARRAY_TASK_ID"'), ""]
    path = os.path.join(jobdir, "job.sh")
    write_atomic(path, "\n".join(lines))
    os.chmod(path, 0o755)
    return path
