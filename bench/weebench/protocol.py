"""The paper's protocol: raise the agent count level by level, stop a chain once every scen
of a level failed ("methods terminate on a map once they fail all 5 seeds"); or, with a
`stop_below` fraction (stop_rule = "half"), once fewer than that share of a level solved.

Pure functions of the finished rows, so a resumed run makes the same decisions.
"""
from dataclasses import dataclass


@dataclass
class ChainState:
    ready: list          # runs that may start now (not finished, their level is open)
    finished: bool       # no run of this chain will ever be needed again
    remaining: int       # upper bound on runs still to do (the stop rule may cut it)


def solved(row):
    return row is not None and row.get("status") == "solved"


def chain_state(sweep, chain, done):
    """done: run_id -> row of finished runs. Levels open in order; a level opens only when the
    previous one is complete and passed the stop rule."""
    for i, level in enumerate(chain.levels):
        runs = sweep.runs(chain, level)
        rows = [done.get(r.run_id) for r in runs]
        todo = [r for r, row in zip(runs, rows) if row is None]
        if todo:
            later = sum(len(chain.scens) for _ in chain.levels[i + 1:])
            return ChainState(todo, False, len(todo) + later)
        n_ok = sum(solved(row) for row in rows)
        if (n_ok == 0) if chain.stop_below is None else (n_ok < chain.stop_below * len(runs)):
            return ChainState([], True, 0)
    return ChainState([], True, 0)


def pending(sweep, done):
    """All runs that may start now, interleaved across chains so workers spread over maps and
    settings: by the run's place in its level (its scen), then by chain. The order is fixed by
    the sweep, not by what finished, so a sweep stopped part way holds every setting of its
    first scens (whole instances), not whole chains."""
    states = [chain_state(sweep, c, done) for c in sweep.chains]
    keyed = []
    for ci, (c, st) in enumerate(zip(sweep.chains, states)):
        place = {s: i for i, s in enumerate(c.scens)}
        keyed += [((place[r.scen], ci), r) for r in st.ready]
    keyed.sort(key=lambda kr: kr[0])
    return [r for _, r in keyed], sum(s.remaining for s in states), all(s.finished for s in states)
