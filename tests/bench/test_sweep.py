"""Sweep expansion: settings x grids x axes x maps -> chains, caps, labels, baselines, run ids."""
import glob
import json
import math
import os
import unittest

import helpers as H
from weebench import params as P, sweep as S

DOC = {
    "name": "t", "table": "speedup", "maps": ["tiny-a", {"name": "tiny-b", "agents": {"stop": 8}}],
    "scens": [1, 2, 3], "agents": {"start": 4, "step": 4, "stop": 40},
    "common": {"suboptimality": 2, "time_limit": 5},
    "axes": {"target_conflicts": [True, False]},
    "settings": [
        {"label": "EECBS", "baseline": True},
        {"label": "WF r={r} wh={wh}", "low_level": "wf", "grid": {"r": [2.5, 5], "wh": [4, 8]}},
    ],
}


class SweepExpansion(unittest.TestCase):
    def setUp(self):
        self.data = H.make_data(H.tempdir(self), agents=12)

    def test_counts_labels_and_axes(self):
        sw = S.parse(DOC, self.data)
        # 2 maps x 2 target values x (1 baseline + 2x2 grid) settings
        self.assertEqual(len(sw.chains), 2 * 2 * 5)
        labels = sorted({c.setting.label for c in sw.chains})
        self.assertEqual(labels, ["EECBS", "WF r=2.5 wh=4", "WF r=2.5 wh=8", "WF r=5 wh=4", "WF r=5 wh=8"])
        c = next(c for c in sw.chains if c.setting.label == "WF r=5 wh=8" and c.map == "tiny-a"
                 and c.setting.params["target_conflicts"])
        self.assertEqual(c.setting.params["r"], 5.0)
        self.assertEqual(c.setting.params["wh"], 8.0)
        self.assertEqual(c.setting.params["suboptimality"], 2.0)
        self.assertEqual(c.setting.baseline, "EECBS")
        self.assertEqual(c.setting.axes_key, "target_conflicts=1")
        self.assertFalse(c.setting.is_baseline)
        b = next(c for c in sw.chains if c.setting.label == "EECBS")
        self.assertTrue(b.setting.is_baseline)
        self.assertEqual(b.setting.baseline, "")
        self.assertTrue(math.isinf(b.setting.params["r"]))

    def test_agent_levels_capped_by_scen_and_map_override(self):
        sw = S.parse(DOC, self.data)
        a = next(c for c in sw.chains if c.map == "tiny-a")
        b = next(c for c in sw.chains if c.map == "tiny-b")
        self.assertEqual(a.levels, (4, 8, 12))          # the scens hold 12 agents
        self.assertEqual(b.levels, (4, 8))              # the map's own stop
        self.assertIsNone(a.stop_below)                 # the paper's rule by default
        self.assertEqual(len(sw.all_runs()), 10 * 3 * 3 + 10 * 2 * 3)

    def test_stop_rules(self):
        def rule(agents):
            return S.parse(dict(DOC, agents=dict(DOC["agents"], **agents)), self.data).chains[0].stop_below
        self.assertIsNone(rule({"stop_rule": "paper"}))
        self.assertEqual(rule({"stop_rule": "half"}), 0.5)
        self.assertEqual(rule({"stop_below": 0.3}), 0.3)
        for bad in ({"stop_rule": "never"}, {"stop_rule": "paper", "stop_below": 0.5}, {"stop_below": 2}):
            with self.assertRaises(ValueError):
                rule(bad)

    def test_reference_kinds_checked(self):
        base = dict(DOC, axes={})  # target conflicts counted is not in the authors' current code
        doc = dict(base, settings=[{"label": "ref", "solver_kind": "eecbs-ref"}])
        self.assertEqual(S.parse(doc, self.data).chains[0].setting.params["solver_kind"], "eecbs-ref")
        for bad in ({"low_level": "wf", "r": 5}, {"low_level": "wo", "wh": 1.1}, {"target_conflicts": True},
                    {"lb": "improved"}, {"high_level": "pp"}):
            with self.assertRaises(ValueError, msg=bad):
                S.parse(dict(base, settings=[dict({"label": "ref", "solver_kind": "eecbs-ref"}, **bad)]), self.data)
        # the W-EECBS branch runs WF; --kind forces a kind on every setting and changes the run ids
        w = S.parse(S.with_kind(dict(base, settings=[{"label": "wf", "low_level": "wf", "r": 5, "wh": 8}]),
                                "w-eecbs-ref"), self.data)
        ours = S.parse(dict(base, settings=[{"label": "wf", "low_level": "wf", "r": 5, "wh": 8}]), self.data)
        self.assertEqual(w.chains[0].setting.params["solver_kind"], "w-eecbs-ref")
        self.assertNotEqual(w.all_runs()[0].run_id, ours.all_runs()[0].run_id)

    def test_list_agents_have_no_stop_rule(self):
        doc = dict(DOC, agents={"list": [10, 2, 6]})
        c = S.parse(doc, self.data).chains[0]
        self.assertEqual(c.levels, (2, 6, 10))
        self.assertEqual(c.stop_below, 0.0)

    def test_run_ids_unique_and_stable(self):
        runs = S.parse(DOC, self.data).all_runs()
        ids = [r.run_id for r in runs]
        self.assertEqual(len(ids), len(set(ids)))
        self.assertEqual(ids, [r.run_id for r in S.parse(json.loads(json.dumps(DOC)), self.data).all_runs()])

    def test_toml_equals_json(self):
        toml = H.write(os.path.join(self.data, "s.toml"), """
name = "t"
table = "speedup"
maps = ["tiny-a", { name = "tiny-b", agents = { stop = 8 } }]
scens = [1, 2, 3]
agents = { start = 4, step = 4, stop = 40 }
[common]
suboptimality = 2
time_limit = 5
[axes]
target_conflicts = [true, false]
[[settings]]
label = "EECBS"
baseline = true
[[settings]]
label = "WF r={r} wh={wh}"
low_level = "wf"
grid = { r = [2.5, 5], wh = [4, 8] }
""")
        a = [r.run_id for r in S.load(toml, self.data).all_runs()]
        b = [r.run_id for r in S.parse(DOC, self.data).all_runs()]
        self.assertEqual(a, b)

    def test_bad_sweeps_are_rejected(self):
        bad = [dict(DOC, settings=[{"label": "x", "nonsense": 1}]),
               dict(DOC, settings=[{"label": "x"}, {"label": "x"}]),
               dict(DOC, settings=[{"label": "a", "baseline": True}, {"label": "b", "baseline": True}]),
               dict(DOC, settings=[{"label": "x", "low_level": "magic"}]),
               dict(DOC, maps=["no-such-map"]),
               dict(DOC, table="pie"),
               {k: v for k, v in DOC.items() if k != "scens"}]
        for doc in bad:
            with self.assertRaises(ValueError, msg=str(doc)):
                S.parse(doc, self.data)

    def test_solver_flags(self):
        p = P.normalize({"low_level": "wf", "r": "inf", "wh": 8, "target_conflicts": True, "bypass": False})
        a = P.solver_args(p)
        self.assertEqual(a[a.index("--r") + 1], "inf")
        self.assertEqual(a[a.index("--wh") + 1], "8")
        self.assertIn("--target-conflicts", a)
        self.assertIn("--no-bypass", a)
        self.assertNotIn("--no-prioritize", a)
        pp = P.solver_args(P.normalize({"high_level": "cbspp", "wh": 1.5}))
        self.assertNotIn("--suboptimality", pp)  # the solver fixes w_so = 10000 for cbspp


class TaskSplit(unittest.TestCase):
    def test_tasks_partition_the_chains(self):
        from weebench import tasks as T
        sw = S.parse(DOC, None, check_files=False)
        for n in (1, 3, 7, len(sw.chains), 100):
            k = T.n_tasks_for(sw, tasks=n)
            got = [c.key for t in range(k) for c in T.chains_of_task(sw, t, k)]
            self.assertEqual(sorted(got), sorted(c.key for c in sw.chains), n)
            self.assertLessEqual(k, len(sw.chains))
        self.assertEqual(T.n_tasks_for(sw, chains_per_task=3), 7)  # 20 chains
        with self.assertRaises(ValueError):
            T.chains_of_task(sw, 5, 5)


class ShippedSweeps(unittest.TestCase):
    def test_all_shipped_sweeps_parse(self):
        files = sorted(glob.glob(os.path.join(H.REPO, "bench", "sweeps", "**", "*.toml"), recursive=True))
        self.assertGreaterEqual(len(files), 10)
        data = os.environ.get("WEECBS_BENCH_DIR")
        for f in files:
            sw = S.load(f, None, check_files=False)
            # against the data's files where it holds the sweep's scen kind (not the generated
            # "fresh" scens of scripts/gen-instances.py --fresh, which live in their own folder)
            if data and os.path.isdir(os.path.join(data, f"scen-{sw.scen_kind}")):
                sw = S.load(f, data, check_files=True)
            self.assertTrue(sw.chains, f)
            # a baseline for every method
            self.assertTrue(all(c.setting.is_baseline or c.setting.baseline for c in sw.chains), f)

    def test_every_table_covers_both_countings(self):
        for folder in ("", "reduced"):
            by_paper = {}
            for f in glob.glob(os.path.join(H.REPO, "bench", "sweeps", folder, "*.toml")):
                sw = S.load(f, None, check_files=False)
                if not sw.paper:  # our own sweeps (e.g. rectangle reasoning) reproduce no table
                    continue
                by_paper.setdefault(sw.paper, set()).update(c.setting.params["target_conflicts"] for c in sw.chains)
            self.assertEqual(set(by_paper), {"table1", "table2", "table3", "table4", "cbspp"}, folder)
            for paper, seen in by_paper.items():
                self.assertEqual(seen, {True, False}, f"{folder or 'full'} {paper}")


if __name__ == "__main__":
    unittest.main()
