"""Grouping run rows the way the tables read them: by sweep, by the target-conflict counting,
by the remaining axis values, by setting."""
from collections import OrderedDict


def parse_axes(key):
    """'target_conflicts=1;suboptimality=2' -> [('target_conflicts', '1'), ('suboptimality', '2')]."""
    return [tuple(p.split("=", 1)) for p in key.split(";") if p] if key else []


def other_axes(key):
    """The axes key without target_conflicts (which the report splits sections by)."""
    return ";".join(f"{k}={v}" for k, v in parse_axes(key) if k != "target_conflicts")


def target_of(row):
    return row.get("target_conflicts") == "1"


def by(rows, keyfn):
    out = OrderedDict()
    for r in rows:
        out.setdefault(keyfn(r), []).append(r)
    return out


# sweep name -> its setting labels in the sweep file's order (bench report fills it from the
# shipped sweep files); rows of several workers finish in any order.
ORDER = {}


def settings_in_order(rows):
    """Setting labels in the sweep file's order when known, else the baseline first and then in
    the order the rows first name them."""
    seen = list(OrderedDict.fromkeys(r["setting"] for r in rows))
    order = ORDER.get(rows[0]["sweep"]) if rows else None
    if order:
        return sorted(seen, key=lambda s: order.index(s) if s in order else len(order))
    base = {r["setting"] for r in rows if r.get("is_baseline") == "1"}
    return sorted(seen, key=lambda s: s not in base)


def map_name(row):
    m = row["map"]
    return m[:-4] if m.endswith(".map") else m


MAP_ORDER = ["Paris_1_256", "den520d", "ht_chantry", "den312d", "empty-48-48", "empty-32-32",
             "random-32-32-10", "random-32-32-20"]  # the paper's order: by decreasing free cells


def maps_in_order(rows):
    names = list(OrderedDict.fromkeys(map_name(r) for r in rows))
    return sorted(names, key=lambda m: (MAP_ORDER.index(m) if m in MAP_ORDER else len(MAP_ORDER), m))
