"""Sweep files (JSON or TOML): load, validate and expand into chains of runs.

A chain is one (map, setting, seed): its runs are every scen at each agent count, and the
paper's protocol walks the agent counts upwards and stops a chain once every scen of a count
failed (`stop_rule = "paper"`, the default), or once fewer than `stop_below` of them solved
(`stop_rule = "half"`, stop_below 0.5, or any `stop_below`; see protocol.py).
"""
import functools
import hashlib
import itertools
import json
import os
from dataclasses import dataclass, field

from . import params as P, solvers

TABLE_KINDS = ("speedup", "llstats", "success", "oracle")


@dataclass(frozen=True)
class Setting:
    label: str
    params: dict = field(hash=False, compare=False)
    axes: tuple = ()             # ((name, value), ...) the axis values this setting was expanded at
    is_baseline: bool = False
    baseline: str = ""          # label of the baseline setting at the same axis values ("" for a baseline)

    @property
    def axes_key(self):
        return ";".join(f"{k}={P.fmt(v)}" for k, v in self.axes)


@dataclass(frozen=True)
class Run:
    sweep: str
    table: str
    map: str
    scen_kind: str
    scen: int
    agents: int
    setting: Setting

    @property
    def scen_file(self):
        return f"{self.map}-{self.scen_kind}-{self.scen}.scen"

    @functools.cached_property
    def run_id(self):
        # Everything that changes what the solver does or how the row is read, nothing else.
        key = [self.sweep, self.setting.label, self.setting.axes_key, self.map, self.scen_kind, self.scen, self.agents,
               sorted((k, P.fmt(v)) for k, v in self.setting.params.items() if P.ID_OPTIONAL.get(k, object()) != v)]
        return hashlib.sha1(json.dumps(key).encode()).hexdigest()[:16]


@dataclass(frozen=True)
class Chain:
    map: str
    setting: Setting
    levels: tuple                # agent counts, ascending
    scens: tuple                 # scen indices
    stop_below: object           # None: the paper's rule (stop once all scens of a count fail); else a fraction

    @property
    def stop_text(self):
        return "all fail" if self.stop_below is None else f"below {self.stop_below:g}"

    @property
    def key(self):
        return f"{self.map}|{self.setting.label}|{self.setting.axes_key}"


@dataclass
class Sweep:
    name: str
    title: str
    table: str
    paper: str
    scen_kind: str
    chains: list
    source: dict                 # the parsed file, frozen into slurm/parallel job folders
    _runs: dict = field(default_factory=dict, repr=False)  # (chain key, level) -> runs; the scheduler asks often

    def runs(self, chain, level):
        key = (chain.key, level)
        if key not in self._runs:
            self._runs[key] = [Run(self.name, self.table, chain.map, self.scen_kind, s, level, chain.setting)
                               for s in chain.scens]
        return self._runs[key]

    def all_runs(self):
        return [r for c in self.chains for lv in c.levels for r in self.runs(c, lv)]


def load_file(path):
    with open(path, "rb") as f:
        data = f.read()
    if path.endswith(".toml"):
        import tomllib
        return tomllib.loads(data.decode())
    return json.loads(data)


def _label(template, values):
    try:
        return template.format(**values)
    except (KeyError, IndexError, ValueError) as e:
        raise ValueError(f"setting label {template!r}: {e}") from None


def _expand_settings(spec):
    """Settings entries, each optionally with a "grid" {param: [values]} expanded as a product."""
    out = []
    for i, s in enumerate(spec):
        s = dict(s)
        if "label" not in s:
            raise ValueError(f"settings[{i}] needs a label")
        grid = s.pop("grid", {})
        names = list(grid)
        for combo in itertools.product(*(grid[n] for n in names)) if names else [()]:
            e = dict(s)
            e.update(zip(names, combo))
            e["label"] = _label(s["label"], e)
            out.append(e)
    return out


def _scen_indices(spec):
    if isinstance(spec, dict):
        return list(range(int(spec["start"]), int(spec["stop"]) + 1))
    return [int(x) for x in spec]


def _levels(spec, cap):
    """Agent counts from {"start","step","stop"} or {"list"}, capped at the agents the scens hold."""
    if "list" in spec:
        lv = sorted({int(k) for k in spec["list"]})
    else:
        start, step, stop = int(spec["start"]), int(spec["step"]), int(spec["stop"])
        if start < 1 or step < 1 or stop < start:
            raise ValueError(f"agents needs 1 <= start <= stop and step >= 1, got {spec}")
        lv = list(range(start, stop + 1, step))
    return tuple(k for k in lv if cap is None or k <= cap)


STOP_RULES = ("paper", "half")


def _stop_below(agents, where):
    """The chain's stop rule from the agents table: None for the paper's (stop once every scen
    of a count failed), else the fraction below which it stops. A list of counts runs them all."""
    rule = agents.get("stop_rule")
    if rule is not None and rule not in STOP_RULES:
        raise ValueError(f"{where}agents.stop_rule must be one of {STOP_RULES}, got {rule!r}")
    if "stop_below" in agents:
        if rule == "paper":
            raise ValueError(f"{where}agents: stop_rule = \"paper\" takes no stop_below")
        v = float(agents["stop_below"])
        if not 0 <= v <= 1:
            raise ValueError(f"{where}agents.stop_below must be in [0, 1], got {v}")
        return v
    if rule == "half":
        return 0.5
    if "list" in agents and rule is None:
        return 0.0
    return None


def scen_agents(path):
    """Number of agents a MovingAI scen file holds (its lines after 'version')."""
    with open(path) as f:
        return sum(1 for line in f if line.strip() and not line.startswith("version"))


def parse(doc, data_dir=None, check_files=True):
    """Builds a Sweep from a parsed file. data_dir holds maps/ and scen-<kind>/."""
    for k in ("name", "maps", "scens", "agents", "settings"):
        if k not in doc:
            raise ValueError(f"sweep needs '{k}'")
    name = str(doc["name"])
    table = doc.get("table", "speedup")
    if table not in TABLE_KINDS:
        raise ValueError(f"table must be one of {TABLE_KINDS}, got {table!r}")
    kind = doc.get("scen_kind", "random")
    scens = _scen_indices(doc["scens"])
    common = dict(doc.get("common", {}))
    axes = doc.get("axes", {})
    axis_names = list(axes)
    settings = _expand_settings(doc["settings"])
    labels = [s["label"] for s in settings]
    if len(set(labels)) != len(labels):
        raise ValueError(f"setting labels must be unique, got {labels}")
    baselines = [s["label"] for s in settings if s.get("baseline")]
    if len(baselines) > 1:
        raise ValueError(f"at most one baseline setting, got {baselines}")
    base = baselines[0] if baselines else ""

    chains = []
    for m in doc["maps"]:
        m = {"name": m} if isinstance(m, str) else dict(m)
        mname = m["name"]
        agents = dict(doc["agents"])
        agents.update(m.get("agents", {}))
        cap = None
        if data_dir is not None and check_files:
            mp = os.path.join(data_dir, "maps", mname + ".map")
            if not os.path.exists(mp):
                raise ValueError(f"map not found: {mp}")
            caps = []
            for s in scens:
                sp = os.path.join(data_dir, f"scen-{kind}", f"{mname}-{kind}-{s}.scen")
                if not os.path.exists(sp):
                    raise ValueError(f"scen not found: {sp}")
                caps.append(scen_agents(sp))
            cap = min(caps)
        levels = _levels(agents, cap)
        stop_below = _stop_below(agents, f"map {mname}: ")
        for combo in itertools.product(*(axes[a] for a in axis_names)) if axis_names else [()]:
            ax = tuple(zip(axis_names, combo))
            for s in settings:
                raw = dict(common)
                raw.update({k: v for k, v in s.items() if k not in ("label", "baseline")})
                raw.update(dict(ax))
                norm = P.normalize(raw)
                solvers.check_params(norm["solver_kind"], norm, f"setting {s['label']!r}: ")
                st = Setting(s["label"], norm, ax, bool(s.get("baseline")),
                             "" if s.get("baseline") else base)
                chains.append(Chain(mname, st, levels, tuple(scens), stop_below))
    return Sweep(name, doc.get("title", name), table, doc.get("paper", ""), kind, chains, doc)


def with_kind(doc, kind):
    """The sweep with every setting run by solver kind `kind` (bench run --kind): a copy, so the
    run ids differ from the same sweep's runs with another kind."""
    if not kind:
        return doc
    doc = json.loads(json.dumps(doc))
    doc["settings"] = [dict(s, solver_kind=kind) for s in doc["settings"]]
    return doc


def load(path, data_dir=None, check_files=True, kind=None):
    return parse(with_kind(load_file(path), kind), data_dir, check_files)
