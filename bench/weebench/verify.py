"""`bench verify CSV [--sample N]`: rerun a sample of solved rows, check the counts come out the same.

Node counts are deterministic (same solver, flags, instance and seed give the same search), so
a rerun must give the same CT expansions, LL expansions and cost. A row names its flags (the
`flags` column); rows written before that column existed get theirs rebuilt from the row's
parameter columns.

The rerun gets a limit SLACK times the row's: a solved run's search does not depend on its limit
(the limit only stops it), and a rerun on a busy machine, or by an old binary that only has the
wall clock, must not time out where the original solved.
"""
import os
import random
import shlex
import subprocess
import tempfile

from . import csvlog, params as P, solvers, stats as St

CHECKED = ("hl_expanded", "ll_expanded", "cost")
SLACK = 10
LIMIT_FLAGS = ("--time-limit", "-t")


def relaxed(flag_list, limit):
    """flag_list with its time limit raised to SLACK * limit."""
    out = list(flag_list)
    for i, f in enumerate(out[:-1]):
        if f in LIMIT_FLAGS:
            out[i + 1] = f"{limit * SLACK:g}"
    return out


def flags_of(row):
    """The row's solver flags: its `flags` column, else rebuilt from its parameter columns."""
    if row.get("flags"):
        return shlex.split(row["flags"])
    e = St.extra(row)
    p = dict(P.DEFAULTS)
    p.update({"high_level": row["high_level"], "low_level": row["low_level"],
              "suboptimality": float(row["suboptimality"]), "r": float(row["r"]), "wh": float(row["wh"]),
              "lb": row["lb_mode"], "target_conflicts": row["target_conflicts"] == "1",
              "prioritize": row["prioritize"] == "1", "bypass": row["bypass"] == "1",
              "target_reasoning": row["target_reasoning"] == "1", "seed": int(row["seed"]),
              "time_limit": float(row["time_limit"]), "memory_limit_mb": int(row.get("memory_limit_mb") or 0)})
    if e.get("heuristic"):
        p["heuristic"] = e["heuristic"]
    if e.get("corridor") == "0":
        p["corridor_reasoning"] = False
    if e.get("rectangle") == "0":
        p["rectangle"] = "off"
    elif e.get("rectangle_kind"):
        p["rectangle"] = e["rectangle_kind"]
    return P.solver_args(p)


def sample(rows, n, seed=1):
    solved = sorted((r for r in rows if St.is_solved(r)), key=lambda r: r["run_id"])
    if n is None or n >= len(solved):
        return solved
    return sorted(random.Random(seed).sample(solved, n), key=lambda r: r["run_id"])


def rerun(row, binary, data_dir, tmp):
    kind = row.get("solver_kind") or "weecbs"
    out = os.path.join(tmp, f"{row['run_id']}.csv")
    if os.path.exists(out):
        os.unlink(out)
    m = os.path.join(data_dir, "maps", row["map"])
    sc = os.path.join(data_dir, f"scen-{row['scen_kind']}", row["scen"])
    limit = float(row["time_limit"])
    argv = solvers.command(kind, binary, m, sc, int(row["agents"]), out, relaxed(flags_of(row), limit))
    try:
        p = subprocess.run(argv, capture_output=True, text=True, timeout=limit * SLACK * 1.5 + 90)
    except subprocess.TimeoutExpired:
        return None, "hung"
    got = solvers.read_csv_last(out)
    if not got or not solvers.exit_ok(kind, p.returncode):
        return None, f"exit {p.returncode}: {' '.join((p.stderr or p.stdout).split())[-200:]}"
    if kind != "weecbs":
        got, _ = solvers.ref_row(got, limit * SLACK)
    return got, ""


def verify(csv_paths, binaries, data_dir, n=None, log=print):
    """Reruns a sample of the solved rows; returns (checked, mismatches: list of text lines)."""
    rows = csvlog.read_many(csv_paths)
    pick = sample(rows, n)
    bad = []
    with tempfile.TemporaryDirectory(prefix="bench-verify-") as tmp:
        for i, r in enumerate(pick, 1):
            kind = r.get("solver_kind") or "weecbs"
            what = f"{r['map']} {r['scen']} k={r['agents']} {r['setting']} [{r['axes']}] ({kind})"
            b = binaries.get(kind)
            if not b:
                bad.append(f"{what}: no {kind} binary given")
                continue
            got, err = rerun(r, b, data_dir, tmp)
            if got is None:
                bad.append(f"{what}: rerun failed ({err})")
                continue
            if got.get("status") != "solved":
                diff = [f"status {got.get('status')}"]
            else:
                diff = [f"{c} {r[c]} -> {got.get(c)}" for c in CHECKED if str(got.get(c)) != str(r[c])]
            if diff:
                bad.append(f"{what}: " + ", ".join(diff))
            log(f"[{i}/{len(pick)}] {what}: {'DIFFERS: ' + ', '.join(diff) if diff else 'same'}")
    return len(pick), bad
