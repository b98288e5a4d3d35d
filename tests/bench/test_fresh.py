"""scripts/gen-instances.py --fresh: scens drawn as MovingAI's random scens, the same files every
time, and a bench sweep over them (scen_kind "fresh", --data)."""
import collections
import filecmp
import json
import os
import subprocess
import sys
import unittest

import helpers as H
from weebench import csvlog

GEN = os.path.join(H.REPO, "scripts", "gen-instances.py")


def read_map(path):
    lines = open(path).read().split("\n")
    at = lines.index("map") + 1
    h = int(lines[1].split()[1])
    return [row for row in lines[at:at + h]]


def bfs(grid, start):
    h, w = len(grid), len(grid[0])
    d, q = {start: 0}, collections.deque([start])
    while q:
        x, y = q.popleft()
        for nx, ny in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
            if 0 <= nx < w and 0 <= ny < h and grid[ny][nx] == "." and (nx, ny) not in d:
                d[(nx, ny)] = d[(x, y)] + 1
                q.append((nx, ny))
    return d


class Fresh(unittest.TestCase):
    def setUp(self):
        self.d = H.tempdir(self)
        self.data = H.make_data(os.path.join(self.d, "data"), agents=12, scens=1)

    def gen(self, out, *extra):
        return subprocess.run([sys.executable, GEN, "--fresh", self.data, out, *extra], capture_output=True, text=True,
                              check=True)

    def test_scens_are_drawn_as_movingai_random_and_repeat(self):
        a, b = os.path.join(self.d, "a"), os.path.join(self.d, "b")
        self.gen(a, "1", "3")
        self.gen(b, "1", "3")
        for m in ("tiny-a", "tiny-b"):
            self.assertEqual(os.path.realpath(os.path.join(a, "maps", m + ".map")),
                             os.path.realpath(os.path.join(self.data, "maps", m + ".map")))
            grid = read_map(os.path.join(self.data, "maps", m + ".map"))
            files = [os.path.join(a, "scen-fresh", f"{m}-fresh-{i}.scen") for i in (1, 2, 3)]
            for f in files:
                self.assertTrue(filecmp.cmp(f, f.replace(a, b), shallow=False), f)  # seeded: the same file
                lines = open(f).read().splitlines()
                self.assertEqual(lines[0], "version 1")
                rows = [line.split("\t") for line in lines[1:]]
                self.assertEqual(len(rows), 12)  # as many as the map's random scen 1
                starts = [(int(r[4]), int(r[5])) for r in rows]
                goals = [(int(r[6]), int(r[7])) for r in rows]
                self.assertEqual(len(set(starts)), 12)
                self.assertEqual(len(set(goals)), 12)
                for r, s, g in zip(rows, starts, goals):
                    self.assertEqual(r[1], m + ".map")
                    self.assertNotEqual(s, g)
                    self.assertEqual(grid[s[1]][s[0]], ".")
                    self.assertEqual(int(r[8]), bfs(grid, s)[g])  # the 4-connected distance, so reachable
            self.assertNotEqual(open(files[0]).read(), open(files[1]).read())  # another index, another draw

    def test_a_sweep_runs_them(self):
        if not (os.path.isfile(H.real_solver()) and os.access(H.real_solver(), os.X_OK)):
            self.skipTest("no solver built (build/core/weecbs); set WEECBS_SOLVER")
        out = os.path.join(self.d, "fresh")
        self.gen(out, "1", "2")
        sweep = H.write(os.path.join(self.d, "s.json"), json.dumps(
            {"name": "fresh", "table": "speedup", "maps": ["tiny-a", "tiny-b"], "scen_kind": "fresh", "scens": [1, 2],
             "agents": {"list": [6]}, "common": {"suboptimality": 2, "time_limit": 5},
             "settings": [{"label": "EECBS", "baseline": True}]}))
        res = os.path.join(self.d, "out")
        H.bench("run", sweep, "--out", res, "--data", out, "--solver", H.real_solver())
        rows = csvlog.read_rows(os.path.join(res, "results.csv"))
        self.assertEqual(len(rows), 4)
        self.assertTrue(all(r["status"] == "solved" and r["scen_kind"] == "fresh" for r in rows), rows)
        self.assertEqual(sorted(r["scen"] for r in rows),
                         ["tiny-a-fresh-1.scen", "tiny-a-fresh-2.scen", "tiny-b-fresh-1.scen", "tiny-b-fresh-2.scen"])


if __name__ == "__main__":
    unittest.main()
