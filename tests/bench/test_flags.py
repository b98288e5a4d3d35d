"""The bench's parameter list (bench/weebench/params.py) and `weecbs --help` agree: every flag the
bench passes is a solver flag with that value, and every solver flag is one the bench can pass
(except the ones listed in NOT_IN_BENCH, with the reason)."""
import re
import subprocess
import unittest

import helpers as H
from weebench import params as P

# Solver flags the bench does not drive (yet): name -> why.
NOT_IN_BENCH = {
    "--clock": "not a sweep parameter: the bench passes --clock cpu to every run (solvers.flags)",
}
INSTANCE = {"--map", "--scen", "--agents"}  # the bench passes these per run, not per setting


def help_flags():
    """flag -> its usage line, for the lines of the solver: section of weecbs --help."""
    out = subprocess.run([H.real_solver(), "--help"], capture_output=True, text=True, check=True).stdout
    section, flags = None, {}
    for line in out.splitlines():
        if line.endswith(":") and not line.startswith(" "):
            section = line[:-1]
            continue
        m = re.match(r"^  (?:-\w, )?(--[a-z-]+)", line)
        if m and section == "solver":
            flags[m.group(1)] = line
    return flags


def bench_variants():
    """Parameter dicts that between them switch every parameter away from its default."""
    out = [P.normalize({})]
    for k, d in P.DEFAULTS.items():
        if k in P.CHOICES:
            out += [P.normalize({k: c}) for c in P.CHOICES[k]]
        elif isinstance(d, bool):
            out.append(P.normalize({k: not d}))
        elif isinstance(d, int):
            out.append(P.normalize({k: 5}))
        else:
            out.append(P.normalize({k: 2.5}))
    return out


class FlagsAgree(unittest.TestCase):
    def test_bench_flags_are_solver_flags(self):
        flags = help_flags()
        self.assertIn("--high-level", flags)
        for p in bench_variants():
            args = P.solver_args(p)
            for i, a in enumerate(args):
                if not a.startswith("--"):
                    continue
                self.assertIn(a, flags, f"bench passes {a}, which weecbs --help does not list")
                value = args[i + 1] if i + 1 < len(args) and not args[i + 1].startswith("--") else None
                if value is not None and re.fullmatch(r"[a-z]+", value) and value != "inf":
                    self.assertRegex(flags[a], rf"\b{value}\b", f"{a} {value}: not among the values weecbs --help lists")

    def test_every_solver_flag_is_reachable_from_the_bench(self):
        passed = {a for p in bench_variants() for a in P.solver_args(p) if a.startswith("--")}
        for f in help_flags():
            if f in INSTANCE or f in NOT_IN_BENCH:
                continue
            self.assertIn(f, passed, f"weecbs takes {f} but no bench parameter passes it (bench/weebench/params.py)")

    def test_solver_runs_the_bench_flags(self):
        data = H.make_data(H.tempdir(self), maps=("tiny-a",), agents=4, scens=1)
        m, s = f"{data}/maps/tiny-a.map", f"{data}/scen-random/tiny-a-random-1.scen"
        for p in bench_variants():
            args = P.solver_args(P.normalize({**{k: v for k, v in p.items()}, "time_limit": 5}))
            r = subprocess.run([H.real_solver(), "--map", m, "--scen", s, "--agents", "4", "--quiet", *args],
                               capture_output=True, text=True)
            self.assertIn(r.returncode, (0, 3), f"{' '.join(args)}: {r.stderr}")


if __name__ == "__main__":
    unittest.main()
