"""The stop rule: agent counts open level by level; a chain stops once a level all failed (the
paper's rule), or below half solved (stop_rule = "half")."""
import unittest

import helpers  # noqa: F401  (puts bench/ on sys.path)
from weebench import protocol, sweep as S

DOC = {"name": "p", "maps": ["m"], "scens": [1, 2, 3, 4], "agents": {"start": 10, "step": 10, "stop": 50},
       "settings": [{"label": "A", "baseline": True}]}


def finish(sw, chain, level, solved):
    """Rows for every run of one level, the first `solved` of them solved."""
    return {r.run_id: {"status": "solved" if i < solved else "timeout"} for i, r in enumerate(sw.runs(chain, level))}


class StopRule(unittest.TestCase):
    def setUp(self):
        self.sw = S.parse(DOC, None, check_files=False)
        self.c = self.sw.chains[0]

    def test_first_level_is_open_alone(self):
        st = protocol.chain_state(self.sw, self.c, {})
        self.assertEqual({r.agents for r in st.ready}, {10})
        self.assertEqual(len(st.ready), 4)
        self.assertEqual(st.remaining, 20)
        self.assertFalse(st.finished)

    def test_level_opens_after_previous_completes(self):
        done = finish(self.sw, self.c, 10, 4)
        partial = dict(list(finish(self.sw, self.c, 20, 4).items())[:2])
        done.update(partial)
        st = protocol.chain_state(self.sw, self.c, done)
        self.assertEqual({r.agents for r in st.ready}, {20})  # 30 waits for the rest of 20
        self.assertEqual(len(st.ready), 2)

    def test_paper_rule_stops_only_when_all_fail(self):
        done = finish(self.sw, self.c, 10, 1)                    # 1 of 4: go on
        self.assertEqual({r.agents for r in protocol.chain_state(self.sw, self.c, done).ready}, {20})
        done.update(finish(self.sw, self.c, 20, 0))              # 0 of 4: stop
        st = protocol.chain_state(self.sw, self.c, done)
        self.assertTrue(st.finished)
        self.assertEqual(st.remaining, 0)

    def test_half_solved_continues_under_half_stops(self):
        self.sw = S.parse(dict(DOC, agents=dict(DOC["agents"], stop_rule="half")), None, check_files=False)
        self.c = self.sw.chains[0]
        done = finish(self.sw, self.c, 10, 2)                    # exactly half: go on
        self.assertEqual({r.agents for r in protocol.chain_state(self.sw, self.c, done).ready}, {20})
        done.update(finish(self.sw, self.c, 20, 1))              # 1 of 4: stop
        st = protocol.chain_state(self.sw, self.c, done)
        self.assertTrue(st.finished)
        self.assertEqual(st.ready, [])
        self.assertEqual(st.remaining, 0)

    def test_all_levels_done(self):
        done = {}
        for k in self.c.levels:
            done.update(finish(self.sw, self.c, k, 4))
        self.assertTrue(protocol.chain_state(self.sw, self.c, done).finished)

    def test_list_mode_never_stops(self):
        sw = S.parse(dict(DOC, agents={"list": [5, 7]}), None, check_files=False)
        c = sw.chains[0]
        done = finish(sw, c, 5, 0)
        self.assertEqual({r.agents for r in protocol.chain_state(sw, c, done).ready}, {7})

    def test_pending_interleaves_chains(self):
        sw = S.parse(dict(DOC, maps=["m", "n"]), None, check_files=False)
        ready, left, finished = protocol.pending(sw, {})
        self.assertEqual([r.map for r in ready[:4]], ["m", "n", "m", "n"])
        self.assertEqual(left, 40)
        self.assertFalse(finished)

    def test_pending_keeps_its_order_as_runs_finish(self):
        # m's first run done: n's first scen still comes before m's second, so a stopped sweep
        # holds both maps' first scens rather than all of m
        sw = S.parse(dict(DOC, maps=["m", "n"]), None, check_files=False)
        first = protocol.pending(sw, {})[0][0]
        ready, _, _ = protocol.pending(sw, {first.run_id: {"status": "solved"}})
        self.assertEqual([(r.map, r.scen) for r in ready[:3]], [("n", 1), ("m", 2), ("n", 2)])



class ReportProgress(unittest.TestCase):
    def test_a_partial_sweep_says_what_is_open(self):
        from weebench import report
        sw = S.parse(dict(DOC, maps=["m", "n"]), None, check_files=False)
        report.SWEEPS["p"] = sw
        try:
            m = next(c for c in sw.chains if c.map == "m")
            rows = [dict(row, map="m.map", run_id=rid) for rid, row in finish(sw, m, 10, 0).items()]
            note = "\n".join(report.progress_note("p", rows))
            self.assertIn("**In progress:** 1 of 2 chains", note)   # m stopped (all failed), n open
            self.assertIn("not started on n", note)
            n = next(c for c in sw.chains if c.map == "n")
            rows += [dict(row, map="n.map", run_id=rid) for rid, row in finish(sw, n, 10, 0).items()]
            self.assertIn("All 2 chains", "\n".join(report.progress_note("p", rows)))
            self.assertEqual(report.progress_note("not-shipped", rows), [])
        finally:
            del report.SWEEPS["p"]


if __name__ == "__main__":
    unittest.main()
