#!/usr/bin/env python3
"""Times each scene under several solvers for docs/solvers.md, "Default solver per scene"
(Python 3 standard library only).

For every scene and solver configuration: `telar-cli run SCENE --duration D --json` with
the configuration's `--set simulation.<key>=...`, REPEAT times; prints one JSON object per
configuration with the median wall seconds per simulated second and the look measurements
of the median run (largest strain, lowest/highest point, the cloths' centroids and boxes,
deepest penetration, health).

usage: scripts/scene-solvers.py [--scenes flag,drop] [--duration 10] [--repeat 3]
                                [--solvers default,rk4,xpbd,implicit] [--xpbd 2,4,8]
                                [--dt 0.0166667]
                                [--long-range on|off] [--cli build/bin/telar-cli]
"""
import argparse
import json
import statistics
import subprocess
import sys

SCENES = ["flag", "flags", "drop", "curtain", "theatre", "strips"]
# The scenes' RK4 settings before the defaults were chosen by this script: dt 1/600 s with
# this many substeps.
RK4_SUBSTEPS = {"flag": 2, "flags": 2, "drop": 2, "curtain": 2, "theatre": 1, "strips": 1}


def configs(scene, solvers, xpbd_substeps, dt, long_range):
    if "default" in solvers:
        yield "scene default", {}
    if "rk4" in solvers:
        yield "rk4", {"integrator": "rk4", "dt": 1.0 / 600.0,
                      "substeps": RK4_SUBSTEPS.get(scene, 1)}
    if "xpbd" in solvers:
        for n in xpbd_substeps:
            c = {"integrator": "xpbd", "dt": dt, "substeps": 1, "solverSubsteps": n}
            if long_range == "off":
                c["longRange"] = "off"
            yield f"xpbd {n}" + (" no long range" if long_range == "off" else ""), c
    if "implicit" in solvers:
        yield "implicit", {"integrator": "implicit", "dt": dt, "substeps": 1}


def run(cli, scene, duration, settings):
    cmd = [cli, "run", scene, "--duration", f"{duration:g}", "--json"]
    for k, v in settings.items():
        cmd += ["--set", f"simulation.{k}={v:.10g}" if isinstance(v, float) else
                f"simulation.{k}={v}"]
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode not in (0, 3):
        sys.exit(f"{' '.join(cmd)}: exit {out.returncode}: {out.stderr}")
    return json.loads(out.stdout)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenes", default=",".join(SCENES))
    ap.add_argument("--duration", type=float, default=10.0)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--xpbd", default="2,4,8")
    ap.add_argument("--solvers", default="default,rk4,xpbd,implicit")
    ap.add_argument("--dt", type=float, default=1.0 / 60.0, help="xpbd and implicit dt")
    ap.add_argument("--long-range", default="on", choices=["on", "off"])
    ap.add_argument("--cli", default="build/bin/telar-cli")
    a = ap.parse_args()
    for scene in a.scenes.split(","):
        for name, settings in configs(scene, a.solvers.split(","),
                                      [int(n) for n in a.xpbd.split(",")], a.dt, a.long_range):
            runs = sorted((run(a.cli, scene, a.duration, settings) for _ in range(a.repeat)),
                          key=lambda r: r["wall"])
            med = runs[len(runs) // 2]
            print(json.dumps({
                "scene": scene, "solver": name, "settings": settings,
                "wallPerSim": statistics.median(r["wall"] / max(r["simulated"], 1e-9)
                                                for r in runs),
                "walls": [round(r["wall"], 3) for r in runs],
                "simulated": med["simulated"], "healthy": med["healthy"],
                "maxStrain": med["maxStrain"], "lowestY": med["lowestY"],
                "highestY": med["highestY"], "maxPenetration": med["maxPenetration"],
                "cloths": [{"name": c["name"], "centroid": c["centroid"], "boxMin": c["boxMin"],
                            "boxMax": c["boxMax"]} for c in med["cloths"]],
            }), flush=True)


if __name__ == "__main__":
    main()
