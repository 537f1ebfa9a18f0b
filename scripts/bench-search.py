#!/usr/bin/env python3
"""Searches the bench's settings for docs/benchmarks.md (Python 3 standard library only).

For a grid N: the smallest structural stiffness K (on a 5% ladder) that keeps the largest
structural strain of `hang`, over the whole run, under 10%; then for each scenario the
largest RK4 time step that stays healthy for the whole run (bisection to 1%). Prints one
JSON object per finding.

"Healthy" is stricter than the world's health check alone, whose limits (10x stretch,
1e4 m/s) are for catching explosions: just past RK4's stability limit a run can pass it
while its energy has grown a thousandfold. A run counts as healthy when the check passes
and its peak structural strain stays under twice the 10% design limit.

usage: scripts/bench-search.py N [--duration S] [--cli build/bin/telar-cli]
"""
import argparse
import json
import math
import subprocess
import sys


def bench(cli, scenario, grid, k, duration, dt=None, repeat=1):
    cmd = [cli, "bench", "--scenario", scenario, "--grid", str(grid), "--stiffness",
           f"{k:g}", "--duration", f"{duration:g}", "--repeat", str(repeat), "--json"]
    if dt is not None:
        cmd += ["--dt", f"{dt:.6g}"]
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode not in (0, 3):
        sys.exit(f"{' '.join(cmd)}: exit {out.returncode}: {out.stderr}")
    return json.loads(out.stdout.strip().splitlines()[-1])


def healthy(r, strain_limit=0.20):
    return r["healthy"] and r["peak_strain"] < strain_limit


def stiffness_for(cli, grid, duration, limit=0.10):
    """Smallest K on a geometric 5% ladder with hang peak_strain (over the run) < limit."""
    # The corner strain goes as N / K: start near K = 2000 N / 32 (9.5% at N = 32), then walk.
    k = 2000.0 * grid / 32.0
    r = bench(cli, "hang", grid, k, duration)
    step = 1.05
    if r["healthy"] and r["peak_strain"] < limit:
        while True:  # walk down while it still holds
            r2 = bench(cli, "hang", grid, k / step, duration)
            if not (r2["healthy"] and r2["peak_strain"] < limit):
                return k, r
            k, r = k / step, r2
    while not (r["healthy"] and r["peak_strain"] < limit):
        k *= step
        r = bench(cli, "hang", grid, k, duration)
    return k, r


def largest_dt(cli, scenario, grid, k, duration):
    """Bisection on dt between a healthy default and an unhealthy multiple of it."""
    def fmt(dt):  # the value passed on the command line is the value tested
        return float(f"{dt:.4g}")

    lo = fmt(bench(cli, scenario, grid, k, duration)["dt"])
    if not healthy(bench(cli, scenario, grid, k, duration, lo)):
        sys.exit(f"{scenario} N={grid} K={k}: not healthy at the default dt {lo}")
    hi = fmt(2.0 * lo)
    while healthy(bench(cli, scenario, grid, k, duration, hi)):
        lo, hi = hi, fmt(2.0 * hi)
    while hi / lo > 1.01:
        mid = fmt(math.sqrt(lo * hi))
        if mid in (lo, hi):
            break
        if healthy(bench(cli, scenario, grid, k, duration, mid)):
            lo = mid
        else:
            hi = mid
    return lo


def main():
    p = argparse.ArgumentParser()
    p.add_argument("grid", type=int)
    p.add_argument("--duration", type=float, default=2.0)
    p.add_argument("--cli", default="build/bin/telar-cli")
    a = p.parse_args()
    k, r = stiffness_for(a.cli, a.grid, a.duration)
    print(json.dumps({"grid": a.grid, "stiffness": round(k, 1), "hang_peak_strain":
                      r["peak_strain"]}), flush=True)
    for scenario in ("hang", "drop"):
        dt = largest_dt(a.cli, scenario, a.grid, round(k, 1), a.duration)
        print(json.dumps({"grid": a.grid, "scenario": scenario, "stiffness": round(k, 1),
                          "largest_healthy_dt": dt}), flush=True)


if __name__ == "__main__":
    main()
