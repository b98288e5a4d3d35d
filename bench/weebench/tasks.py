"""Splitting a sweep into array tasks for Slurm or GNU parallel. A task owns whole chains, so
the stop rule runs inside one task, and writes its own CSV: tasks/task-<id>.csv."""
import json
import os
import shlex
import sys

from .atomic import write_atomic

BENCH = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "bench"))


def chains_of_task(sweep, task_id, n_tasks):
    """Round-robin over the chains in file order, which interleaves maps and settings."""
    if not 0 <= task_id < n_tasks:
        raise ValueError(f"task id {task_id} outside 0..{n_tasks - 1}")
    return [c for i, c in enumerate(sweep.chains) if i % n_tasks == task_id]


def n_tasks_for(sweep, tasks=None, chains_per_task=None):
    n = len(sweep.chains)
    if tasks:
        return max(1, min(int(tasks), n))
    per = max(1, int(chains_per_task or 1))
    return max(1, (n + per - 1) // per)


def task_csv(jobdir, task_id):
    return os.path.join(jobdir, "tasks", f"task-{task_id:04d}.csv")


def freeze(sweep, jobdir, n_tasks, solver, data_dir, engine, refs=None):
    """Writes jobdir/job.json: the sweep as parsed plus how to run it, so tasks that start later
    (or on other hosts) see exactly what was submitted."""
    os.makedirs(os.path.join(jobdir, "tasks"), exist_ok=True)
    os.makedirs(os.path.join(jobdir, "logs"), exist_ok=True)
    job = {"sweep": sweep.source, "tasks": n_tasks, "solver": os.path.abspath(solver),
           "data": os.path.abspath(data_dir), "engine": engine}
    for k, v in (refs or {}).items():  # reference / reference_w binaries, when the sweep runs them
        if v:
            job[k] = os.path.abspath(v)
    path = os.path.join(jobdir, "job.json")
    write_atomic(path, json.dumps(job, indent=1) + "\n")
    return path


def task_command(jobdir, task_id_expr):
    """The shell command that runs one task ($SLURM_ARRAY_TASK_ID or parallel's {})."""
    return (f"{shlex.quote(sys.executable)} {shlex.quote(BENCH)} task {shlex.quote(os.path.abspath(jobdir))} "
            f"--task-id {task_id_expr}")
