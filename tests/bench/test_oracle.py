"""bench report's adaptive-r comparison (weebench/oracle.py) against hand-computed examples."""
import math
import unittest

import helpers as H  # noqa: F401  (puts bench/ on sys.path)
from weebench import columns, oracle, report


def row(setting, r, scen, status, runtime, agents=10):
    x = dict.fromkeys(columns.ALL, "")
    x.update({"setting": setting, "r": r, "map": "m.map", "scen_index": str(scen), "agents": str(agents), "seed": "0",
              "status": status, "runtime_s": str(runtime), "time_limit": "10", "axes": "suboptimality=2",
              "suboptimality": "2"})
    return x


# Four instances; fixed r = 1, 5, inf and adaptive (A):
#   1: r1 2.0, r5 1.0, rinf 4.0, A 0.8  -> oracle 1.0, A/oracle 0.8, A beats r5 (differ 25%)
#   2: r1 1.0, r5 3.0, rinf 2.0, A 1.5  -> oracle 1.0, 1.5, A beats r5 (2x)
#   3: r1 t/o, r5 2.0, rinf 2.0, A 2.04 -> oracle 2.0, 1.02, within 5%: not counted
#   4: r1 t/o, r5 1.0, rinf 3.0, A t/o  -> oracle 1.0, A charged 10: 10x, loses to r5
ROWS = [row("r1", "1", 1, "solved", 2.0), row("r5", "5", 1, "solved", 1.0), row("rinf", "inf", 1, "solved", 4.0),
        row("A", "adaptive", 1, "solved", 0.8),
        row("r1", "1", 2, "solved", 1.0), row("r5", "5", 2, "solved", 3.0), row("rinf", "inf", 2, "solved", 2.0),
        row("A", "adaptive", 2, "solved", 1.5),
        row("r1", "1", 3, "timeout", 10), row("r5", "5", 3, "solved", 2.0), row("rinf", "inf", 3, "solved", 2.0),
        row("A", "adaptive", 3, "solved", 2.04),
        row("r1", "1", 4, "timeout", 10), row("r5", "5", 4, "solved", 1.0), row("rinf", "inf", 4, "solved", 3.0),
        row("A", "adaptive", 4, "timeout", 10)]


class Oracle(unittest.TestCase):
    def test_hand_computed(self):
        c = oracle.compare(ROWS)
        self.assertEqual(c["n"], 4)
        self.assertEqual((c["differ"], c["won"]), (3, 2))
        self.assertAlmostEqual(c["wins"], 2 / 3)
        self.assertEqual(c["solved"], {"adaptive": 3, "r = 5": 4, "oracle": 4})
        self.assertAlmostEqual(c["median_oracle"], (1.02 + 1.5) / 2)
        self.assertAlmostEqual(c["worst_r5"], 10.0)
        self.assertEqual(c["best_r"], {1.0: 1, 5.0: 3})  # ties go to the smaller r
        # per-map best r: geometric means r1 200^(1/4), r5 6^(1/4), rinf 48^(1/4) -> r5;
        # adaptive / r5 = 0.8, 0.5, 1.02, 10 -> median 0.91
        self.assertEqual(c["map_best_r"], {("m.map", 10): 5.0})
        self.assertAlmostEqual(c["median_map_best"], (0.8 + 1.02) / 2)

    def test_by_ll_nodes(self):
        # LL nodes = 1000 x the runtimes; an unsolved run counts as infinitely many nodes
        rows = [dict(r, ll_expanded=str(float(r["runtime_s"]) * 1000)) for r in ROWS]
        c = oracle.compare(rows, "ll")
        self.assertEqual(c["n"], 4)
        self.assertAlmostEqual(c["median_oracle"], (1.02 + 1.5) / 2)
        self.assertEqual(c["worst_r5"], math.inf)
        self.assertEqual(c["solved"], {"adaptive": 3, "r = 5": 4, "oracle": 4})

    def test_grid_skips_adaptive(self):
        # Fig 4's (r, w_h) grid reads r as a number: an adaptive row is no point of it
        rows = [dict(r, baseline="EECBS", low_level="wf", wh="8", is_baseline="0") for r in ROWS]
        self.assertIsNone(report.grid_cells(rows))  # r at one w_h only: no grid, and no ValueError

    def test_against_baseline(self):
        # EECBS as the baseline: 1.6, 3.0, t/o, 0.5 -> it solved 1, 2 and 4; adaptive 0.8, 1.5, 2.04, t/o
        # speedups 2.0, 2.0 and 0.5 / 10 (adaptive charged its limit on 4): median 2.0; faster on 2 of 3;
        # adaptive solved 3 = EECBS's 3, but not instance 4, which EECBS solved
        base = [dict(row("EECBS", "inf", i, st, t), is_baseline="1", cost="100")
                for i, st, t in ((1, "solved", 1.6), (2, "solved", 3.0), (3, "timeout", 10), (4, "solved", 0.5))]
        c = oracle.against_baseline([dict(r, cost="100") for r in ROWS] + base)
        self.assertEqual(c["n"], 3)
        self.assertAlmostEqual(c["median"], 2.0)
        self.assertAlmostEqual(c["faster"], 2 / 3)
        self.assertEqual((c["solved"], c["base_solved"], c["lost"]), (3, 3, 1))
        self.assertTrue(c["not_lose"])
        self.assertIsNone(oracle.against_baseline(ROWS))  # no baseline rows
        # EECBS is no fixed r of WF: with it as focal, the oracle comparison is that of ROWS alone
        focal = [dict(r, low_level="focal") for r in base]
        self.assertEqual(oracle.compare(ROWS + focal)["median_oracle"], oracle.compare(ROWS)["median_oracle"])
        self.assertEqual(oracle.compare(ROWS + focal)["best_r"], {1.0: 1, 5.0: 3})

    def test_every_seed_run(self):
        # EECBS and adaptive at seeds 0 and 1 (seed 0 as in test_against_baseline); seed 1:
        #   EECBS t/o, 2.0, 4.0, 1.0; adaptive 1.0, t/o, 2.0, 0.5
        # every run: EECBS solved 3 + 3, adaptive 3 + 3; speedups over EECBS's 6 solved runs
        #   2.0, 2.0, 0.05 (seed 0) and 0.2, 2.0, 2.0 (seed 1): median 2.0, faster on 4 of 6;
        #   EECBS solved and adaptive not: instance 4 at seed 0, instance 2 at seed 1
        base = [dict(row("EECBS", "inf", i, st, t), is_baseline="1", low_level="focal")
                for i, st, t in ((1, "solved", 1.6), (2, "solved", 3.0), (3, "timeout", 10), (4, "solved", 0.5))]
        s1 = [dict(row("EECBS s1", "inf", i, st, t), seed="1", low_level="focal")
              for i, st, t in ((1, "timeout", 10), (2, "solved", 2.0), (3, "solved", 4.0), (4, "solved", 1.0))]
        s1 += [dict(row("A s1", "adaptive", i, st, t), seed="1")
               for i, st, t in ((1, "solved", 1.0), (2, "timeout", 10), (3, "solved", 2.0), (4, "solved", 0.5))]
        rows = [dict(r, cost="100") for r in ROWS + base + s1]
        runs = oracle.every_seed_run(rows)
        self.assertEqual(len(runs), 16)  # r1, r5 and rinf ran at seed 0 only: not in it
        self.assertEqual({r["setting"] for r in runs}, {"EECBS", "A"})
        c = oracle.against_baseline(runs)
        self.assertEqual((c["n"], c["solved"], c["base_solved"], c["lost"]), (6, 6, 6, 2))
        self.assertAlmostEqual(c["median"], 2.0)
        self.assertAlmostEqual(c["faster"], 4 / 6)
        self.assertTrue(c["not_lose"])
        lines = oracle._baseline_rows("suboptimality=1.1", rows)
        self.assertEqual([x[2] for x in lines], ["seed 0", "every run, seeds 0, 1"])
        self.assertEqual(lines[0][3:6], [3, "3 / 3", 1])  # the lowest seed alone, as test_against_baseline
        # a low-w_so sweep of EECBS and adaptive alone (no fixed r): the table against the baseline still
        low = [dict(r, sweep="low", suboptimality="1.1", axes="suboptimality=1.1") for r in rows
               if r["setting"] in ("EECBS", "EECBS s1", "A", "A s1")]
        md = "\n".join(oracle.pooled_section(oracle.pool_rows({"low": low}, "low", ["low"]), "low", ["low"]))
        self.assertIn("| every run, seeds 0, 1 | 6 | 6 / 6 | 2 |", md)
        self.assertNotIn("| runtime |", md)
        # the baseline at one seed only (the w_so 2 sweeps: seeds of r = 5 and adaptive): no such view
        self.assertEqual(oracle.every_seed_run([r for r in rows if r["setting"] != "EECBS s1"]), [])

    def test_median_over_seeds(self):
        # seeds 1 and 2 of r5 and A on instances 1 and 2 (instance 2's r5 lacks seed 2: left out):
        #   1: r5 1.0, 3.0, 2.0 -> 2.0 (seed 2); A 0.8, 1.2, t/o -> 1.2 (seed 1): A beats r5, 0.6
        seeds = [dict(row("r5 s1", "5", 1, "solved", 3.0), seed="1"), dict(row("r5 s2", "5", 1, "solved", 2.0), seed="2"),
                 dict(row("A s1", "adaptive", 1, "solved", 1.2), seed="1"),
                 dict(row("A s2", "adaptive", 1, "timeout", 10), seed="2"),
                 dict(row("r5 s1", "5", 2, "solved", 1.0), seed="1"),
                 dict(row("A s1", "adaptive", 2, "solved", 1.0), seed="1"),
                 dict(row("A s2", "adaptive", 2, "solved", 1.0), seed="2")]
        med, n = oracle.median_over_seeds(ROWS + seeds)
        self.assertEqual(n, 3)
        self.assertEqual(sorted((r["setting"], r["scen_index"], r["runtime_s"], r["seed"]) for r in med),
                         [("A", "1", "1.2", "median"), ("r5", "1", "2.0", "median")])
        c = oracle.compare(med)
        self.assertEqual((c["n"], c["differ"], c["wins"]), (1, 1, 1.0))
        self.assertAlmostEqual(c["worst_r5"], 0.6)
        # the single-run view keeps seed 0 only, as before the seeds ran
        self.assertEqual(oracle.compare(oracle.first_seed(ROWS + seeds)), oracle.compare(ROWS))
        self.assertEqual(oracle.median_over_seeds(ROWS), ([], 1))

    def test_pooled(self):
        # two sets of the same settings on other scens: pooled, the goals are judged over both at once
        rows = [dict(r, ll_expanded=str(float(r["runtime_s"]) * 1000)) for r in ROWS]
        a = [dict(r, sweep="set-a") for r in rows[:8]]  # instances 1-2: adaptive beats r5 on both
        b = [dict(r, sweep="set-b") for r in rows[8:]]  # instances 3-4: a tie and a loss
        by = {"set-a": a, "set-b": b}
        md = "\n".join(oracle.pooled_section(oracle.pool_rows(by, "both sets", ["set-a", "set-b"]), "both sets",
                                              ["set-a", "set-b"]))
        self.assertIn("## Pooled: both sets", md)
        self.assertIn("(4 instances)", md)
        runtime = next(line for line in md.splitlines() if "| runtime |" in line)
        self.assertIn("| 4 | 2 of 3 (66.7%) | 3 / 4 / 4 |", runtime)  # as oracle.compare(ROWS) above
        self.assertTrue(runtime.endswith("| no |"))  # solves fewer than r5, worst 10x
        self.assertIn("| m | 4 | 2 of 3 (66.7%) |", md)  # the per-map table
        # below w_so 2 the goal is against the baseline, not r = 5: no verdict in this table
        low = [dict(r, suboptimality="1.5", axes="suboptimality=1.5") for r in a]
        md = "\n".join(oracle.pooled_section(oracle.pool_rows({"low": low}, "low", ["low"]), "low", ["low"]))
        self.assertTrue(next(line for line in md.splitlines() if "| runtime |" in line).endswith("| - |"))
        with self.assertRaisesRegex(ValueError, "no rows of sweep"):
            oracle.pool_rows(by, "x", ["set-a", "set-c"])
        with self.assertRaisesRegex(ValueError, "both ran m.map scen 1"):
            oracle.pool_rows({"set-a": a, "set-b": a}, "x", ["set-a", "set-b"])
        self.assertEqual(report.parse_pools(["p=set-a, set-b"]), [("p", ["set-a", "set-b"])])
        for bad in ("set-a,set-b", "p=", "=set-a"):
            with self.assertRaises(ValueError):
                report.parse_pools([bad])

    def test_pool_note(self):
        # a pool is marked "Not a verdict yet" naming exactly the pooled sweeps with open chains
        by = {"done": [], "running": [], "unshipped": []}
        chains = {"done": [], "running": [("chain", "state")], "unshipped": None}
        saved = report.open_chains
        report.open_chains = lambda name, rows: chains[name]
        try:
            self.assertEqual(report.pool_note(["done", "unshipped"], by), [])
            note = report.pool_note(["done", "running", "unshipped"], by)
        finally:
            report.open_chains = saved
        self.assertTrue(note[0].startswith("**Not a verdict yet:** `running` still in progress"))
        self.assertNotIn("`done`", note[0])

    def test_no_adaptive_rows(self):
        self.assertIsNone(oracle.compare([r for r in ROWS if r["r"] != "adaptive"]))
        self.assertAlmostEqual(oracle.compare(ROWS[:4])["median_oracle"], 0.8)
        self.assertTrue(math.isnan(oracle.compare(ROWS[:4])["wins"]) is False)


if __name__ == "__main__":
    unittest.main()
