#!/usr/bin/env python3
"""Variants of the adaptive walk (env AR_MARGIN, AR_SAMPLES, AR_LSCALE of variant.patch) on the
even scens 3-14 of adaptive-r-even without Paris_1_256 (seen data: an exploration, not a check),
w_so 2, seed 0, 2 at a time; one row per run in OUT.csv, scored by score.py.
Usage: variants.py SOLVER DATA OUT.csv NAME=ENV:VALUE,...   (SOLVER: built with variant.patch;
the committed runs: base= M0.2=AR_MARGIN:0.2 M0.3=AR_MARGIN:0.3 S16=AR_SAMPLES:16
S32=AR_SAMPLES:32 L0.5=AR_LSCALE:0.5 L0.25=AR_LSCALE:0.25 L2=AR_LSCALE:2)"""
import concurrent.futures as cf, csv, os, re, subprocess, sys
solver, data, out = sys.argv[1:4]
variants = [a.split("=", 1) for a in sys.argv[4:]]
counts = {"empty-32-32": 512, "empty-48-48": 900, "den312d": 250, "den520d": 500, "ht_chantry": 450}
jobs = []
for name, envs in variants:
    env = dict(os.environ)
    for kv in filter(None, envs.split(",")):
        k, v = kv.split(":")
        env[k] = v
    for m, k in counts.items():
        for s in range(3, 15):
            jobs.append((name, m, s, k, env))
def run(j):
    name, m, s, k, env = j
    p = subprocess.run([solver, "-m", f"{data}/maps/{m}.map", "-a", f"{data}/scen-even/{m}-even-{s}.scen", "-k", str(k),
                        "--high-level", "eecbs", "--low-level", "wf", "-w", "2", "--wh", "8", "--r", "adaptive",
                        "--seed", "0", "-t", "30", "--clock", "cpu"], env=env, capture_output=True, text=True)
    line = p.stdout.strip().splitlines()[-1]
    st = line.split()[0]
    ll = int(re.search(r"ll_expanded=(\d+)", line).group(1))
    rt = float(re.search(r"runtime=([\d.]+)s", line).group(1))
    return name, m, s, st, ll, rt
with cf.ThreadPoolExecutor(2) as ex, open(out, "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["variant", "map", "scen", "status", "ll_expanded", "runtime_s"])
    for r in ex.map(run, jobs):
        w.writerow(r)
