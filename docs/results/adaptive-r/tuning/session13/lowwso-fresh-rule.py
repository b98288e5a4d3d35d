#!/usr/bin/env python3
"""A solver's --r adaptive on adaptive-r-lowwso-fresh's instances (fresh scens 1-5, its maps and
counts), w_so 1.1 and 1.5, w_h 8, seed 0, 30 s of CPU, 2 at a time; one row per run.
Usage: lowwso-fresh-rule.py SOLVER FRESH_DATA OUT.csv   (FRESH_DATA: scripts/gen-instances.py --fresh's folder)
Here with the rule of d8883d3 (snapshot 9b8b6bb), after that sweep's verdict was read: lowwso-fresh-d8883d3.csv."""
import concurrent.futures as cf, csv, re, subprocess, sys
solver, data, out = sys.argv[1:4]
counts = {"empty-32-32": 500, "empty-48-48": 900, "random-32-32-10": 400, "random-32-32-20": 350, "den312d": 250,
          "den520d": 1000, "ht_chantry": 600, "Paris_1_256": 1000}
jobs = [(w, m, s) for w in ("1.1", "1.5") for m in counts for s in range(1, 6)]
def run(j):
    w, m, s = j
    p = subprocess.run([solver, "-m", f"{data}/maps/{m}.map", "-a", f"{data}/scen-fresh/{m}-fresh-{s}.scen", "-k", str(counts[m]),
                        "--high-level", "eecbs", "--low-level", "wf", "-w", w, "--wh", "8", "--r", "adaptive", "--seed", "0",
                        "-t", "30", "--clock", "cpu"], capture_output=True, text=True)
    line = p.stdout.strip().splitlines()[-1]
    return w, m, s, line.split()[0], re.search(r"ll_expanded=(\d+)", line).group(1), re.search(r"runtime=([\d.]+)s", line).group(1)
with cf.ThreadPoolExecutor(2) as ex, open(out, "w", newline="") as f:
    wr = csv.writer(f)
    wr.writerow(["suboptimality", "map", "scen", "status", "ll_expanded", "runtime_s"])
    for r in ex.map(run, jobs):
        wr.writerow(r)
        f.flush()
