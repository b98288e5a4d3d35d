"""`bench parallel`: the same array tasks run by GNU parallel, locally or over SSH hosts."""
import os
import shlex

from .atomic import write_atomic
from . import tasks as T


def write_script(sweep, jobdir, solver, data_dir, n_tasks, jobs=1, sshloginfile=None, refs=None):
    T.freeze(sweep, jobdir, n_tasks, solver, data_dir, "parallel", refs)
    jobdir = os.path.abspath(jobdir)
    remote = f" --sshloginfile {shlex.quote(os.path.abspath(sshloginfile))} --workdir ..." if sshloginfile else ""
    lines = ["#!/bin/bash",
             "# Runs every array task with GNU parallel; hosts given by --sshloginfile must see this",
             "# folder, the solver and the data at the same paths (a shared filesystem).",
             "set -euo pipefail",
             f"seq 0 {n_tasks - 1} | parallel --jobs {int(jobs)}{remote} --joblog {shlex.quote(jobdir)}/logs/parallel.log \\",
             f"  {T.task_command(jobdir, '{}')} '>' {shlex.quote(jobdir)}/logs/task-{{}}.out '2>&1'", ""]
    path = os.path.join(jobdir, "run.sh")
    write_atomic(path, "\n".join(lines))
    os.chmod(path, 0o755)
    return path
