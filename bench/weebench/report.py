"""`bench report`: the paper's tables and plots from run CSVs, as one Markdown file."""
import os
import time

from . import csvlog, fmt as F, groups as G, oracle as OR, paper_values as PV, plots as PL, stats as St
from .atomic import write_atomic

TARGET_TITLE = {True: "target conflicts counted (the paper's original code: Tables 1-4)",
                False: "target conflicts not counted (the March 2024 update: Tables A1, A2)"}


def _slug(s):
    return "".join(c if c.isalnum() or c in "-_" else "-" for c in s).strip("-")


def _ref_cells(ref, n):
    return list(ref) if ref else ["-"] * n


def speedup_section(rows, name):
    """Rows: one per method setting x other axis values; the paper's columns, then the paper's numbers."""
    out = []
    paper = rows[0].get("paper", "")
    for tgt, trows in sorted(G.by(rows, G.target_of).items(), key=lambda kv: not kv[0]):
        out.append(f"#### {TARGET_TITLE[tgt]}\n")
        body = []
        for ax_key, arows in G.by(trows, lambda r: G.other_axes(r["axes"])).items():
            base = next((r["setting"] for r in arows if r["is_baseline"] == "1"), None)
            if base is None:
                continue
            for s in G.settings_in_order(arows):
                if s == base:
                    continue
                c = St.compare(arows, s, base, axes=arows[0]["axes"])
                cpu = St.compare(arows, s, base, axes=arows[0]["axes"], clock=St.cpu_time)
                sample = next(r for r in arows if r["setting"] == s)
                ref = PV.speedup_ref(paper, tgt, sample)
                body.append([s, ax_key.replace(";", ", ") or "-", F.num(c["max"]), F.num(c["median"]),
                             F.num(c["geomean"]), F.pct(c["faster"]), f"{c['solved']}/{c['base_solved']}",
                             F.num(c["cost_ratio"]), F.num(cpu["median"]) if cpu else "-"] +
                            ([F.num(ref[0]), F.num(ref[1]), f"{ref[2]}%", f"{ref[3]}/{ref[4]}"] if ref else ["-"] * 4))
        out.append(F.table(["method", "axes", "max", "median", "geo mean", "% faster", "# solved vs baseline",
                            "cost / baseline", "median by CPU time", "paper max", "paper median", "paper % faster", "paper solved"], body))
        out.append("")
        out += per_map_table(trows)
        out += work_table(trows)
    return out


def work_table(trows):
    """Table 4's point across all maps: medians of method / baseline work where both solved."""
    body = []
    for ax_key, arows in G.by(trows, lambda r: G.other_axes(r["axes"])).items():
        base = next((r["setting"] for r in arows if r["is_baseline"] == "1"), None)
        for s in [x for x in G.settings_in_order(arows) if x != base] if base else []:
            w = St.work_ratios(arows, s, base, axes=arows[0]["axes"])
            if w["n"]:
                body.append([s, ax_key.replace(";", ", ") or "-", w["n"], F.num(w["ll_nodes"]),
                             F.num(w["ct_nodes"]), F.num(w["ll_per_call"])])
    if not body:
        return []
    return ["Work relative to the baseline, medians over the instances both solved:", "",
            F.table(["method", "axes", "instances", "total LL nodes", "CT nodes + bypasses", "LL nodes per call"],
                    body), ""]


def per_map_table(trows):
    """Median speedup (and solved / baseline solved) per map: where a method helps and where not."""
    maps = G.maps_in_order(trows)
    body = []
    for ax_key, arows in G.by(trows, lambda r: G.other_axes(r["axes"])).items():
        base = next((r["setting"] for r in arows if r["is_baseline"] == "1"), None)
        for s in [x for x in G.settings_in_order(arows) if x != base] if base else []:
            cells = []
            for m in maps:
                mrows = [r for r in arows if G.map_name(r) == m]
                c = St.compare(mrows, s, base, axes=arows[0]["axes"])
                cells.append(f"{F.num(c['median'])} ({c['solved']}/{c['base_solved']})" if c["n"] or c["solved"] else "-")
            body.append([s, ax_key.replace(";", ", ") or "-"] + cells)
    if not body or len(maps) < 2:
        return []
    return ["Median speedup per map (method solved / baseline solved):", "",
            F.table(["method", "axes"] + maps, body), ""]


def llstats_section(rows, name):
    out = []
    paper = rows[0].get("paper", "")
    for (tgt, k), grows in sorted(G.by(rows, lambda r: (G.target_of(r), int(r["agents"]))).items(),
                                  key=lambda kv: (not kv[0][0], kv[0][1])):
        maps = ", ".join(G.maps_in_order(grows))
        out.append(f"#### {maps}, {k} agents, {TARGET_TITLE[tgt]}\n")
        settings = G.settings_in_order(grows)
        base = next((r["setting"] for r in grows if r["is_baseline"] == "1"), settings[0])
        wb = St.work(grows, base, lambda r: True)
        body = []
        for s in settings:
            w = St.work(grows, s, lambda r: True)
            sample = next(r for r in grows if r["setting"] == s)
            ref = PV.llstats_ref(paper, tgt, k, sample)
            body.append([s, F.num(w["ll_nodes"]), F.num(w["ct_nodes"]), F.num(w["ll_per_call"]),
                         F.num(wb["runtime"] / w["runtime"]), f"{w['solved']}/{w['n']}", F.num(w["runtime"])] +
                        ([F.num(ref[0]), F.num(ref[1]), F.num(ref[2]), F.num(ref[3])] if ref else ["-"] * 4))
        out.append(F.table(["method", "total LL nodes", "CT nodes + bypasses", "LL nodes per call", "speedup",
                            "solved", "mean runtime s", "paper LL nodes", "paper CT + bypasses",
                            "paper LL per call", "paper speedup"], body))
        out.append("")
    return out


def success_section(rows, name):
    out = []
    maps = G.maps_in_order(rows)
    for tgt, trows in sorted(G.by(rows, G.target_of).items(), key=lambda kv: not kv[0]):
        out.append(f"#### {TARGET_TITLE[tgt]}\n")
        body = []
        for ax_key, arows in G.by(trows, lambda r: G.other_axes(r["axes"])).items():
            for s in G.settings_in_order(arows):
                cells = []
                for m in maps:
                    mrows = [r for r in arows if G.map_name(r) == m]
                    # Denominator: every instance any setting ran on this map at these axes, so a
                    # setting whose chain stopped early is charged with the counts it never tried.
                    inst = {(r["scen_index"], r["agents"]) for r in mrows}
                    ok = sum(St.is_solved(r) for r in mrows if r["setting"] == s)
                    top = max([int(r["agents"]) for r in mrows if r["setting"] == s and St.is_solved(r)] or [0])
                    cells.append(f"{ok}/{len(inst)} (max {top})")
                body.append([s, ax_key.replace(";", ", ") or "-"] + cells)
        out.append(F.table(["method", "axes"] + [f"{m} solved (largest k)" for m in maps], body))
        out.append("")
    return out


SECTIONS = {"speedup": speedup_section, "llstats": llstats_section, "success": success_section,
            "oracle": OR.oracle_section}


def overview(rows_by_sweep):
    body = []
    for name, rows in rows_by_sweep.items():
        commits = sorted({r["commit"] for r in rows if r.get("commit")})
        limits = sorted({float(r["time_limit"]) for r in rows})
        scens = sorted({int(r["scen_index"]) for r in rows})
        agents = sorted({int(r["agents"]) for r in rows})
        cpu = sum(float(r["wall_s"] or 0) for r in rows)
        body.append([name, len(rows), sum(St.is_solved(r) for r in rows), ", ".join(F.num(x) for x in limits),
                     len(G.maps_in_order(rows)), f"{scens[0]}-{scens[-1]}" if scens else "-",
                     f"{agents[0]}-{agents[-1]}" if agents else "-", f"{cpu / 3600:.2f}",
                     ", ".join(c[:12] for c in commits) or "-"])
    return F.table(["sweep", "runs", "solved", "time limit s", "maps", "scens", "agents", "run hours",
                    "solver commit"], body)


def sweep_titles():
    """Titles of the sweeps shipped in bench/sweeps (the run CSV carries only their names)."""
    import glob
    from . import sweep as S
    out = {}
    root = os.path.join(os.path.dirname(__file__), "..", "sweeps")
    for f in glob.glob(os.path.join(root, "**", "*.toml"), recursive=True) + glob.glob(os.path.join(root, "**", "*.json"), recursive=True):
        try:
            doc = S.load_file(f)
            out[str(doc["name"])] = str(doc.get("title", doc["name"]))
        except (OSError, ValueError, KeyError):
            continue
    return out


def write(csv_paths, out_dir, preamble=None, title="Benchmark results", plots_on=True):
    rows = csvlog.read_many(csv_paths)
    if not rows:
        raise ValueError("no rows in " + ", ".join(csv_paths))
    os.makedirs(out_dir, exist_ok=True)
    by_sweep = G.by(rows, lambda r: r["sweep"])
    md = [f"# {title}", ""]
    if preamble:
        with open(preamble) as f:
            md += [f.read().rstrip(), ""]
    commits = sorted({r["commit"] for r in rows if r.get("commit")})
    md += ["## Runs", "", f"Generated {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())} by `bench report` "
           f"from {len(rows)} runs; solver commit {', '.join(commits) or 'unknown'}.", "", overview(by_sweep), ""]
    titles = sweep_titles()
    for name, srows in by_sweep.items():
        kind = srows[0]["table"]
        md += [f"## {titles.get(name, name)}" + (f" (`{name}`)" if name in titles else ""), ""]
        md += SECTIONS.get(kind, speedup_section)(srows, name)
        if plots_on:
            figs = []
            if kind == "speedup" and PL.speedup_vs_agents(srows, os.path.join(out_dir, f"{_slug(name)}-speedup.png"),
                                                                  f"{name}: speedup vs agents"):
                figs.append((f"{_slug(name)}-speedup.png", "speedup against agents per map"))
            if PL.success_vs_agents(srows, os.path.join(out_dir, f"{_slug(name)}-success.png"),
                                             f"{name}: success rate"):
                figs.append((f"{_slug(name)}-success.png", "success rate against agents per map"))
            if kind in ("llstats", "speedup") and PL.llcall_vs_ct(
                    srows, os.path.join(out_dir, f"{_slug(name)}-llcall.png"), f"{name}: LL nodes per call vs CT nodes"):
                figs.append((f"{_slug(name)}-llcall.png", "low-level nodes per call against CT nodes + bypasses"))
            md += [f"![{name}: {cap}]({fn})" for fn, cap in figs] + [""]
    path = os.path.join(out_dir, "README.md")
    write_atomic(path, "\n".join(md) + "\n")
    return path

