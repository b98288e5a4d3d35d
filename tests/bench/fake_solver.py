#!/usr/bin/python3
"""A stand-in for weecbs in the bench tests: same flags and --stats CSV, controllable cost.

Solves when agents <= FAKE_SOLVE_UPTO (default 20), else times out; sleeps FAKE_SLEEP seconds
(a timeout sleeps too); runtime = FAKE_RUNTIME_<label> or 0.5 * agents / 10 (wf runs twice as
fast). Every start is logged to FAKE_LOG, so tests can tell a redone run from a new one.
"""
import csv
import os
import sys
import time

HEADER = ("map,scen,agents,high_level,low_level,suboptimality,r,wh,lb_mode,target_conflicts,prioritize,bypass,"
          "target_reasoning,seed,time_limit,status,runtime_s,preprocess_s,cost,lb,root_lb,root_cost,hl_expanded,"
          "hl_generated,ll_calls,ll_expanded,ll_generated,bypasses,cardinal,semi,non,target_splits,from_cleanup,"
          "from_open,from_focal,new_counter").split(",")


def main(argv):
    if argv == ["--help"]:  # like weecbs --help; FAKE_NO_CLOCK: a solver from before --clock
        print("usage: weecbs --map M.map --scen S.scen --agents K [options]")
        if not os.environ.get("FAKE_NO_CLOCK"):
            print("  --clock cpu|wall          clock of the limit and runtime_s")
        return 0
    a = {}
    flags = set()
    i = 0
    while i < len(argv):
        if argv[i] in ("--quiet", "--target-conflicts", "--no-prioritize", "--no-bypass", "--no-target"):
            flags.add(argv[i])
            i += 1
        else:
            a[argv[i]] = argv[i + 1]
            i += 2
    k = int(a["--agents"])
    low = a.get("--low-level", "focal")
    if os.environ.get("FAKE_LOG"):
        with open(os.environ["FAKE_LOG"], "a") as f:
            f.write(f"{os.path.basename(a['--scen'])} {k} {low} {a.get('--r', 'inf')} {'--target-conflicts' in flags}"
                    f" {a.get('--clock', '-')}\n")
    time.sleep(float(os.environ.get("FAKE_SLEEP", "0")))
    solved = k <= int(os.environ.get("FAKE_SOLVE_UPTO", "20"))
    rt = 0.05 * k * (0.5 if low == "wf" else 1.0)
    status = "solved" if solved else "timeout"
    if not solved:
        rt = float(a.get("--time-limit", "60"))
    row = dict.fromkeys(HEADER, "0")
    row.update({"map": os.path.basename(a["--map"]), "scen": os.path.basename(a["--scen"]), "agents": k,
                "high_level": a.get("--high-level", "eecbs"), "low_level": low,
                "suboptimality": a.get("--suboptimality", "1.2"), "r": a.get("--r", "inf"), "wh": a.get("--wh", "1"),
                "lb_mode": a.get("--lb", "naive"), "target_conflicts": int("--target-conflicts" in flags),
                "time_limit": a.get("--time-limit", "60"), "status": status, "runtime_s": rt,
                "cost": 10 * k if solved else -1, "lb": 9 * k, "ll_calls": k, "ll_expanded": 100 * k,
                "hl_generated": 3, "bypasses": 1, "new_counter": 7})
    new = not os.path.exists(a["--stats"])
    with open(a["--stats"], "a", newline="") as f:
        w = csv.DictWriter(f, HEADER)
        if new:
            w.writeheader()
        w.writerow(row)
    return 0 if solved else 3


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
