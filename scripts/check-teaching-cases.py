#!/usr/bin/env python3
"""Runs every suggested run of the bundled teaching cases (maps/*.presets, not gen-*) with the CLI,
each with --trace, and prints what the trace shows as a Markdown table: the numbers
maps/README.md quotes. tests/viewer/test_teaching_cases.cpp checks the same claims in ctest.

Usage: scripts/check-teaching-cases.py [--weecbs build/core/weecbs] [--maps maps]
"""
import argparse
import json
import os
import shlex
import subprocess
import sys
import tempfile


def summarize(trace):
    ev = trace['events']
    nodes = {e['id']: e for e in ev if e['e'] == 'node'}
    split = next((e['split'] for e in ev if e['e'] == 'expand' and e['node'] == 0), None)
    res = trace['result']
    w = trace['instance']['width']
    cell = lambda c: f'({c // w},{c % w})'
    root = '-'
    if split:
        root = f"{split['card']} {split['type']} a{split['a1']}/a{split['a2']} {cell(split['cell1'])} t={split['t']}"
    statuses = {}
    for n in nodes.values():
        statuses[n['status']] = statuses.get(n['status'], 0) + 1
    bypass = sum(1 for n in nodes.values() if n['bypass'])
    ranges = sum(1 for n in nodes.values() for c in n['constraints'] if c[1] == 0 and c[5] > c[4])
    lengths = sum(1 for n in nodes.values() for c in n['constraints'] if c[1] in (2, 3))
    return {
        'status': res['status'], 'cost': res['cost'], 'lb': res['lb'],
        'ct': f"{res['hl_generated']} gen / {res['hl_expanded']} exp ({len(nodes)} in tree)",
        'root': root, 'bypass': bypass, 'infeasible': statuses.get('infeasible', 0),
        'discarded': statuses.get('discarded', 0), 'range': ranges, 'length': lengths,
        'll': f"{res['ll_calls']} / {res['ll_expanded']}",
    }


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser()
    ap.add_argument('--weecbs', default=os.path.join(here, '..', 'build', 'core', 'weecbs'))
    ap.add_argument('--maps', default=os.path.join(here, '..', 'maps'))
    a = ap.parse_args()
    print('| case | run | status | cost / LB | CT nodes | root split | bypass | infeasible | range / length constraints | LL calls / expanded |')
    print('| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |')
    ok = True
    for runs in sorted(f for f in os.listdir(a.maps) if f.endswith('.presets') and not f.startswith('gen-')):
        name = runs[:-8]
        scen = os.path.join(a.maps, name + '.scen')
        with open(scen) as f:
            k = sum(1 for line in f if line.strip() and not line.startswith('version'))
        for line in open(os.path.join(a.maps, runs)):
            line = line.strip()
            if not line or line.startswith('#'):
                continue
            label, flags = line.split(': -', 1)
            flags = '-' + flags
            with tempfile.TemporaryDirectory() as tmp:
                path = os.path.join(tmp, 't.json')
                cmd = [a.weecbs, '-m', os.path.join(a.maps, name + '.map'), '-a', scen, '-k', str(k), '--quiet', '--trace', path] + shlex.split(flags)
                r = subprocess.run(cmd, capture_output=True, text=True)
                if r.returncode not in (0, 3):
                    print(f'{name} {label}: {r.stderr.strip()}', file=sys.stderr)
                    ok = False
                    continue
                s = summarize(json.load(open(path)))
            print(f"| {name} | {label} (`{flags}`) | {s['status']} | {s['cost']} / {s['lb']} | {s['ct']} | {s['root']} | {s['bypass']} | "
                  f"{s['infeasible']} | {s['range']} / {s['length']} | {s['ll']} |")
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
