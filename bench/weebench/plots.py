"""PNG plots (matplotlib, headless): speedup and success rate against agents per map,
low-level nodes per call against CT nodes, and adaptive r against r = 5 and the oracle."""
import io
import math
import textwrap
from collections import defaultdict

from . import groups as G, stats as St
from .atomic import write_atomic


def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _save(fig, path):
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=90)
    write_atomic(path, buf.getvalue(), "wb")


def _grid(n):
    cols = min(4, n)
    return (n + cols - 1) // cols, cols


def _colors(keys):
    """One colour per line key across all subplots, so a method looks the same on every map."""
    cyc = ["C%d" % i for i in range(10)]
    base = sorted({k[:2] for k in keys})
    return {k: cyc[base.index(k[:2]) % 10] for k in keys}


def _ncol(labels, n_subplot_cols):
    """Legend columns that fit the figure width (about 13 characters per inch at size 7)."""
    width_chars = 4 * n_subplot_cols * 13
    return max(1, min(4, len(labels), width_chars // (max(len(x) for x in labels) + 6)))


def _legend_room(labels, nc, nr):
    if not labels:
        return 0.02
    rows = math.ceil(len(labels) / _ncol(labels, nc))
    return min(0.5, (0.15 + 0.16 * rows) / (3.2 * nr))


def _line_label(setting, axes):
    return setting + (f" [{axes.replace(';', ', ')}]" if axes else "")


def _map_grid(plt, nmaps, width=4):
    """The per-map grids' common start: up to 4 subplots a row, one per map."""
    nr, nc = _grid(nmaps)
    fig, axs = plt.subplots(nr, nc, figsize=(width * nc, 3.2 * nr), squeeze=False)
    return nr, nc, fig, axs


def _finish_map_grid(plt, fig, axs, nmaps, nr, nc, path, title, colorbar=None):
    """The per-map grids' common end: blank spare axes, one legend (the fullest subplot's) or
    the colorbar (image, label) shared by all maps, the title, layout and the PNG."""
    for ax in list(axs.flat)[nmaps:]:
        ax.axis("off")
    if colorbar is not None:
        image, label = colorbar
        fig.colorbar(image, ax=axs.ravel().tolist(), shrink=0.8, label=label)
        fig.suptitle(title, fontsize=10)
    else:
        handles, labels = [], []
        for ax in axs.flat:
            h, l = ax.get_legend_handles_labels()
            if len(l) > len(labels):
                handles, labels = h, l
        if labels:
            fig.legend(handles, labels, loc="lower center", ncol=_ncol(labels, nc), fontsize=7)
        fig.suptitle(title, fontsize=10)
        fig.tight_layout(rect=(0, _legend_room(labels, nc, nr), 1, 0.96))
    _save(fig, path)
    plt.close(fig)
    return True


def _line_key(r):
    """A line of the per-map plots: setting, its other axes' values, target conflicts on/off."""
    return (r["setting"], G.other_axes(r["axes"]), G.target_of(r))


def _plot_line(ax, xs, ys, key, colors):
    s, ax_key, tgt = key
    ax.plot(xs, ys, marker="o", ms=3, ls="-" if tgt else "--", color=colors[key],
            label=_line_label(s, ax_key) + (" target" if tgt else ""))


def _agents_axes(ax, m, ylabel):
    ax.set_title(m, fontsize=9)
    ax.set_xlabel("agents", fontsize=8)
    ax.set_ylabel(ylabel, fontsize=8)
    ax.tick_params(labelsize=7)


def speedup_vs_agents(rows, path, title):
    """Per map: median over scens of T_baseline / T_method where both solved (timeouts left out, as
    the paper's plots do), one line per method setting and axis values."""
    plt = _plt()
    maps = G.maps_in_order(rows)
    if not maps:
        return False
    idx = {(r["setting"], St.instance(r)): r for r in rows}
    nr, nc, fig, axs = _map_grid(plt, len(maps))
    pts = defaultdict(lambda: defaultdict(lambda: defaultdict(list)))
    for r in rows:
        if r["is_baseline"] == "1" or not r["baseline"]:
            continue
        b = idx.get((r["baseline"], St.instance(r)))
        if St.is_solved(r) and St.is_solved(b):
            pts[G.map_name(r)][_line_key(r)][int(r["agents"])].append(St.runtime(b) / St.runtime(r))
    colors = _colors([k for m in pts.values() for k in m])
    for ax, m in zip(axs.flat, maps):
        for key, series in sorted(pts[m].items()):
            xs = sorted(series)
            _plot_line(ax, xs, [St.median(series[x]) for x in xs], key, colors)
        ax.axhline(1, color="gray", lw=0.8, ls="--")
        ax.set_yscale("log")
        _agents_axes(ax, m, "speedup")
    return _finish_map_grid(plt, fig, axs, len(maps), nr, nc, path,
                            title + " (median over scens; solid: target conflicts counted, dashed: not)")


def success_vs_agents(rows, path, title):
    """Per map: share of scens solved at each agent count, one line per setting and axis values.
    Counts the scens a setting never ran at that count (its chain had stopped) as failures."""
    plt = _plt()
    maps = G.maps_in_order(rows)
    if not maps:
        return False
    nr, nc, fig, axs = _map_grid(plt, len(maps))
    colors = _colors({_line_key(r) for r in rows})
    for ax, m in zip(axs.flat, maps):
        mrows = [r for r in rows if G.map_name(r) == m]
        levels = sorted({int(r["agents"]) for r in mrows})
        nscen = len({r["scen_index"] for r in mrows}) or 1
        lines = defaultdict(lambda: defaultdict(int))
        for r in mrows:
            lines[_line_key(r)][int(r["agents"])] += St.is_solved(r)
        for key, solved in sorted(lines.items()):
            _plot_line(ax, levels, [solved.get(k, 0) / nscen for k in levels], key, colors)
        ax.set_ylim(-0.05, 1.05)
        _agents_axes(ax, m, "success rate")
    return _finish_map_grid(plt, fig, axs, len(maps), nr, nc, path,
                            title + " (solid: target conflicts counted, dashed: not)")


def llcall_vs_ct(rows, path, title):
    """One point per solved run: CT nodes + bypasses against low-level nodes per call, log-log."""
    plt = _plt()
    pts = defaultdict(lambda: ([], []))
    for r in rows:
        if not St.is_solved(r) or not int(r["ll_calls"] or 0):
            continue
        xs, ys = pts[(r["setting"], G.target_of(r))]
        xs.append(St.ct_nodes(r))
        ys.append(int(r["ll_expanded"]) / int(r["ll_calls"]))
    if not pts:
        return False
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    order = G.settings_in_order(rows)
    for (s, tgt), (xs, ys) in sorted(pts.items(), key=lambda kv: (order.index(kv[0][0]), not kv[0][1])):
        ax.scatter(xs, ys, s=10, alpha=0.6, marker="o" if tgt else "x", color=f"C{order.index(s) % 10}",
                   label=f"{s} ({'target' if tgt else 'no target'})")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("CT nodes + bypasses")
    ax.set_ylabel("low-level nodes expanded per call")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=7)
    fig.tight_layout()
    _save(fig, path)
    plt.close(fig)
    return True


def metric_vs_agents(rows, path, title, metric, ylabel, logy=True):
    """Per map: mean of metric(row) over the solved runs at each agent count, one line per
    setting and axis values (the paper's Fig 2: cardinal conflicts and symmetry reasoning used;
    Fig 5: CT nodes)."""
    plt = _plt()
    maps = G.maps_in_order(rows)
    if not maps:
        return False
    nr, nc, fig, axs = _map_grid(plt, len(maps))
    colors = _colors({_line_key(r) for r in rows})
    any_pts = False
    for ax, m in zip(axs.flat, maps):
        lines = defaultdict(lambda: defaultdict(list))
        for r in rows:
            if G.map_name(r) == m and St.is_solved(r):
                lines[_line_key(r)][int(r["agents"])].append(metric(r))
        for key, series in sorted(lines.items()):
            xs = sorted(series)
            ys = [sum(series[x]) / len(series[x]) for x in xs]
            any_pts = True
            _plot_line(ax, xs, [max(y, 0.5) if logy else y for y in ys], key, colors)
        if logy:
            ax.set_yscale("log")
        _agents_axes(ax, m, ylabel)
    if not any_pts:
        plt.close(fig)
        return False
    return _finish_map_grid(plt, fig, axs, len(maps), nr, nc, path,
                            title + " (mean over solved scens; solid: target conflicts counted, dashed: not)")


def grid_heatmap(cells, r_values, wh_values, path, title):
    """The paper's Fig 4 as heatmaps: per map, the median speedup at each (r, w_h) of the grid.
    cells: map -> {(r, wh): median speedup}. If r, not w_h, drives performance, the colours
    change down a column (r) and hardly along a row (w_h)."""
    plt = _plt()
    import matplotlib.colors as mcolors
    maps = list(cells)
    if not maps or len(r_values) < 2 or len(wh_values) < 2:
        return False
    nr, nc, fig, axs = _map_grid(plt, len(maps), width=3.6)
    vals = [v for m in maps for v in cells[m].values() if v == v and v > 0]
    lo, hi = (min(vals), max(vals)) if vals else (0.5, 2)
    norm = mcolors.LogNorm(vmin=min(lo, 0.99), vmax=max(hi, 1.01))
    for ax, m in zip(axs.flat, maps):
        z = [[cells[m].get((r, wh), math.nan) for wh in wh_values] for r in r_values]
        im = ax.imshow(z, cmap="RdYlGn", norm=norm, aspect="auto")
        for i, row in enumerate(z):
            for j, v in enumerate(row):
                if v == v:
                    ax.text(j, i, f"{v:.2g}", ha="center", va="center", fontsize=7)
        ax.set_xticks(range(len(wh_values)), [f"{w:g}" for w in wh_values], fontsize=7)
        ax.set_yticks(range(len(r_values)), [f"{r:g}" for r in r_values], fontsize=7)
        ax.set_xlabel("w_h", fontsize=8)
        ax.set_ylabel("r", fontsize=8)
        ax.set_title(m, fontsize=9)
    return _finish_map_grid(plt, fig, axs, len(maps), nr, nc, path, title, colorbar=(im, "median speedup"))


def oracle_scatter(c, path, title):
    """Adaptive r per instance (oracle.compare's points, one axes key): left, its runtime against
    r = 5's (log-log; the diagonal and the 5% band around it; unsolved runs at the time limit,
    drawn as crosses); right, the share of instances within x times the oracle's runtime, for
    adaptive and for r = 5. False when there is nothing to draw (no r = 5, or no other fixed r)."""
    pts = [p for p in (c or {}).get("points", []) if not math.isnan(p[2])]
    if not pts or c["n_fixed"] < 2:
        return False
    plt = _plt()
    limit = c["limit"]
    fig, (ax, cdf) = plt.subplots(1, 2, figsize=(10, 4.2))
    maps = G.maps_in_order([{"map": p[0][0]} for p in pts])
    color = {m: "C%d" % (i % 10) for i, m in enumerate(maps)}
    for m in maps:
        mp = [p for p in pts if G.map_name({"map": p[0][0]}) == m]
        done = [p for p in mp if p[1] < limit and p[2] < limit]
        out = [p for p in mp if p[1] >= limit or p[2] >= limit]
        ax.scatter([p[2] for p in done], [p[1] for p in done], s=18, color=color[m], label=m)
        if out:
            ax.scatter([p[2] for p in out], [p[1] for p in out], s=30, marker="x", color=color[m])
    lo = min(min(p[1], p[2]) for p in pts) / 1.5
    hi = max(max(p[1], p[2]) for p in pts) * 1.5
    ax.plot([lo, hi], [lo, hi], color="k", lw=0.8)
    ax.fill_between([lo, hi], [lo / 1.05, hi / 1.05], [lo * 1.05, hi * 1.05], color="k", alpha=0.08, lw=0)
    ax.set(xscale="log", yscale="log", xlim=(lo, hi), ylim=(lo, hi), xlabel="r = 5 runtime s",
           ylabel="adaptive runtime s")
    ax.text(0.03, 0.97, f"below the diagonal: adaptive faster\ncrosses: a timeout (at {limit:g} s)",
            transform=ax.transAxes, va="top", fontsize=7)
    ax.legend(fontsize=7, loc="lower right")
    for idx, label, style in ((1, "adaptive", "-"), (2, "r = 5", "--")):
        ratios = sorted(p[idx] / p[3] for p in pts)
        xs = [min(1.0, ratios[0])] + ratios
        ys = [0.0] + [(i + 1) / len(ratios) for i in range(len(ratios))]
        cdf.step(xs, ys, where="post", ls=style, label=label)
    cdf.set(xscale="log", xlabel="runtime / oracle's (best fixed r per instance)", ylabel="share of instances",
            ylim=(0, 1.02))
    cdf.grid(alpha=0.3)
    cdf.legend(fontsize=8, loc="lower right")
    fig.suptitle("\n".join(textwrap.wrap(title, 110)), fontsize=9)
    fig.tight_layout()
    _save(fig, path)
    plt.close(fig)
    return True
