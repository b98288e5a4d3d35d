#!/usr/bin/python3
"""A stand-in for the authors' EECBS / W-EECBS binary in the bench tests: their CLI (-m -a -k -t
-o --suboptimality, boolean options as `--name 1|0`, --useWeightedFocalSearch --r_weight
--h_weight) and their CSV (CBS::saveResults: header written when the file is new, the
W-EECBS branch's parameter columns first), so CI needs no reference build.

Solves when k <= FAKE_SOLVE_UPTO (default 20), else times out (solution cost -1); runtime
0.01 * k CPU seconds (weighted focal search half), preprocessing 0.25 s; 2 bypasses, 3 CT nodes
generated. Every call is logged to FAKE_LOG as its argv.
"""
import os
import sys

HEADER = ("mapFile,agentsFile,agentNum,cutoffTime,seed,suboptimality,useWeightedFocalSearch,r_weight,h_weight,"
          "runtime,#high-level expanded,#high-level generated,#low-level expanded,#low-level generated,"
          "solution cost,min f value,root g value, root f value,#adopt bypasses,cardinal conflicts,"
          "standard conflicts,rectangle conflicts,corridor conflicts,target conflicts,mutex conflicts,"
          "chosen from cleanup,chosen from open,chosen from focal,#solve MVCs,#merge MDDs,#solve 2 agents,"
          "#memoization,cost error,distance error,runtime of building heuristic graph,runtime of solving MVC,"
          "runtime of detecting conflicts,runtime of rectangle conflicts,runtime of corridor conflicts,"
          "runtime of mutex conflicts,runtime of building MDDs,runtime of building constraint tables,"
          "runtime of building CATs,runtime of path finding,runtime of generating child nodes,"
          "preprocessing runtime,solver name,instance name")

SHORT = {"-m": "mapFile", "-a": "agentsFile", "-k": "agentNum", "-t": "cutoffTime", "-o": "output", "-s": "screen"}


def main(argv):
    if os.environ.get("FAKE_LOG"):
        with open(os.environ["FAKE_LOG"], "a") as f:
            f.write(" ".join(argv) + "\n")
    a = {}
    i = 0
    while i < len(argv):
        k = argv[i]
        if i + 1 >= len(argv):
            print(f"the required argument for option '{k}' is missing", file=sys.stderr)
            return 1
        a[SHORT.get(k, k.lstrip("-"))] = argv[i + 1]
        i += 2
    for need in ("mapFile", "agentsFile", "agentNum", "output"):
        if need not in a:
            print(f"the option '--{need}' is required but missing", file=sys.stderr)
            return 1
    k = int(a["agentNum"])
    wf = a.get("useWeightedFocalSearch", "0") in ("1", "true")
    solved = k <= int(os.environ.get("FAKE_SOLVE_UPTO", "20"))
    limit = float(a.get("cutoffTime", "7200"))
    rt = 0.01 * k * (0.5 if wf else 1.0) if solved else limit + 0.001
    vals = {"mapFile": a["mapFile"], "agentsFile": a["agentsFile"], "agentNum": k, "cutoffTime": a.get("cutoffTime"),
            "seed": a.get("seed", 0), "suboptimality": a.get("suboptimality", "1.2"),
            "useWeightedFocalSearch": int(wf), "r_weight": a.get("r_weight", 4), "h_weight": a.get("h_weight", 2),
            "runtime": rt, "#high-level expanded": 1, "#high-level generated": 3, "#low-level expanded": 50 * k,
            "#low-level generated": 120 * k, "solution cost": 10 * k if solved else -1, "min f value": 9 * k,
            "root g value": 9 * k, " root f value": 9 * k, "#adopt bypasses": 2, "cardinal conflicts": 1,
            "target conflicts": 0, "chosen from cleanup": 1, "chosen from open": 0, "chosen from focal": 2,
            "preprocessing runtime": 0.25, "solver name": "EECBS with WDG", "instance name": a["agentsFile"]}
    cols = HEADER.split(",")
    new = not os.path.exists(a["output"])
    with open(a["output"], "a") as f:
        if new:
            f.write(HEADER + "\n")
        f.write(",".join(str(vals.get(c, 0)) for c in cols) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
