"""Where the solver, the data and the repository are, with the documented defaults."""
import os
import subprocess

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def default_data():
    """$WEECBS_BENCH_DIR, else ../shared/mapf-bench beside the checkout (the README's default)."""
    env = os.environ.get("WEECBS_BENCH_DIR")
    if env:
        return env
    return os.path.abspath(os.path.join(REPO, "..", "shared", "mapf-bench"))


def default_solver():
    env = os.environ.get("WEECBS_SOLVER")
    if env:
        return env
    return os.path.join(os.environ.get("WEECBS_BUILD_DIR", os.path.join(REPO, "build")), "core", "weecbs")


def solver_commit(solver):
    """The commit the solver was built from: <solver>.commit when a snapshot build left one,
    else git HEAD of this checkout (+dirty if core/ has local changes)."""
    stamp = solver + ".commit"
    if os.path.exists(stamp):
        with open(stamp) as f:
            return f.read().strip()
    src = REPO
    try:
        head = subprocess.run(["git", "-C", src, "rev-parse", "HEAD"], capture_output=True, text=True,
                              timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "-C", src, "status", "--porcelain", "--", "core"], capture_output=True,
                               text=True, timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""
    return head + ("+dirty" if head and dirty else "")


def reference_commit(binary):
    """The commit of a reference build: <binary>.commit, else git HEAD of the checkout the binary
    was built in (a folder above it, outside this repository), else ""."""
    stamp = binary + ".commit"
    if os.path.exists(stamp):
        with open(stamp) as f:
            return f.read().strip()
    d = os.path.dirname(os.path.abspath(binary))
    for _ in range(3):
        if os.path.isdir(os.path.join(d, ".git")) and not d.startswith(REPO):
            try:
                return subprocess.run(["git", "-C", d, "rev-parse", "HEAD"], capture_output=True, text=True,
                                      timeout=10).stdout.strip()
            except (OSError, subprocess.SubprocessError):
                return ""
        d = os.path.dirname(d)
    return ""


def default_reference(kind):
    """$WEECBS_REFERENCE (eecbs-ref) or $WEECBS_REFERENCE_W (w-eecbs-ref), else ""."""
    return os.environ.get("WEECBS_REFERENCE_W" if kind == "w-eecbs-ref" else "WEECBS_REFERENCE", "")
