#!/usr/bin/env python3
"""Turns `telar-cli bench --sweep --json` output into the Markdown table of docs/solvers.md.

usage: telar-cli bench --sweep --json --threads 2 > sweep.jsonl
       python3 scripts/sweep-table.py sweep.jsonl

One row per solver run: wall seconds per simulated second against strain. A row is marked
"front" when no other healthy row of the same scenario and N is both faster and less
strained (lower peak strain over the run, issue 13; lower max strain at the end for rows
without a peak strain): the Pareto front.
"""
import json
import sys


def label(r):
    name = r["integrator"]
    if r.get("substeps"):
        name += f" ×{r['substeps']}"
    if r.get("limit_rounds"):
        name += f" limit {100 * r['stretch_limit']:g} % +{r['limit_rounds']} rounds"
    return name


def main(path):
    rows = [json.loads(line) for line in open(path, encoding="utf-8") if line.strip()]
    print("| scenario | N | solver | dt (s) | wall s / sim s | stretch (m) | max strain | "
          "peak strain | overshoot (mm) | peak speed (m/s) | penetration (m) | asymmetry (m) | "
          "healthy | front |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        if r.get("skipped"):
            print(f"| {r['scenario']} | {r['grid']} | {label(r)} | {r['dt']:.3g} | skipped "
                  f"(predicted {r['predicted_wall_s']:.0f} s) | | | | | | | | | |")
            continue
        peers = [q for q in rows if not q.get("skipped") and q["healthy"]
                 and q["scenario"] == r["scenario"] and q["grid"] == r["grid"] and q is not r]
        key = "peak_strain" if "peak_strain" in r else "max_strain"
        dominated = any(q["wall_per_sim_s"] <= r["wall_per_sim_s"]
                        and q[key] <= r[key]
                        and (q["wall_per_sim_s"] < r["wall_per_sim_s"]
                             or q[key] < r[key]) for q in peers)
        front = "yes" if r["healthy"] and not dominated else ""
        print(f"| {r['scenario']} | {r['grid']} | {label(r)} | {r['dt']:.3g} | "
              f"{r['wall_per_sim_s']:.3f} | {r['stretch']:.4f} | {r['max_strain']:.3f} | "
              f"{r['peak_strain']:.3f} | {1e3 * r.get('overshoot', 0):.1f} | "
              f"{r.get('peak_speed', 0):.2f} | {r['penetration']:.1e} | {r['asymmetry']:.0e} | "
              f"{'yes' if r['healthy'] else 'NO'} | {front} |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
