"""Checks that an OBJ + PC2 export of a Telar recording loads in Blender and reproduces the
recorded positions through the Mesh Cache modifier.

    blender -b --python-exit-code 1 --python tests/blender/check_pc2.py -- REC.telarrec OUT_DIR

OUT_DIR is what `telar-cli export REC --format obj-pc2 -o OUT_DIR` wrote. For every cloth it
imports <cloth>.obj, adds a MESH_CACHE modifier reading <cloth>.pc2, evaluates a few frames
and compares every vertex with the recording (read by telarrec.py, independently of the C++
reader). Two ways are checked:
  raw:  OBJ imported without axis conversion; the modifier's axes left at their defaults,
        so Blender's coordinates are Telar's (y up);
  y-up: OBJ imported the usual way (forward -Z, up Y). Blender 3.4's importer keeps the
        mesh data as written and puts the y-up -> z-up turn in the object's transform, so
        the modifier's axes stay at their defaults and the world positions are Telar's
        (x, y, z) seen as Blender's (x, -z, y).
Positions are compared in world space (object transform applied).
Exit status 0 when every position matches to 1e-5 m, 1 otherwise.
"""
import os
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import telarrec  # noqa: E402

TOLERANCE = 1e-5


def import_obj(path, forward, up):
    before = set(bpy.data.objects)
    if hasattr(bpy.ops.import_scene, "obj"):
        bpy.ops.import_scene.obj(filepath=path, split_mode="OFF", axis_forward=forward,
                                 axis_up=up)
    else:  # Blender 4: only the C++ importer
        bpy.ops.wm.obj_import(filepath=path, forward_axis=forward.replace("-", "NEGATIVE_")
                              if forward.startswith("-") else forward, up_axis=up)
    new = [o for o in bpy.data.objects if o not in before]
    assert len(new) == 1, "expected one object from %s, got %d" % (path, len(new))
    return new[0]


def check(rec, out_dir, mode):
    worst = 0.0
    for c in rec["cloths"]:
        name = "".join(ch if ch.isalnum() or ch in "-_." else "_" for ch in c["name"]) or "cloth"
        obj_path = os.path.join(out_dir, name + ".obj")
        pc2_path = os.path.join(out_dir, name + ".pc2")
        if mode == "raw":
            obj = import_obj(obj_path, "Y", "Z")
        else:
            obj = import_obj(obj_path, "-Z", "Y")
        mesh_n = len(obj.data.vertices)
        assert mesh_n == c["vertices"], "%s: %d vertices in Blender, %d recorded" % (
            obj_path, mesh_n, c["vertices"])
        mod = obj.modifiers.new("TelarCache", "MESH_CACHE")
        mod.cache_format = "PC2"
        mod.filepath = pc2_path
        mod.frame_start = 0.0
        n = len(rec["frames"])
        for k in sorted({0, 1, n // 3, n // 2, n - 1}):
            bpy.context.scene.frame_set(k)
            dg = bpy.context.evaluated_depsgraph_get()
            ev = obj.evaluated_get(dg)
            m = ev.to_mesh()
            want = rec["frames"][k]["cloths"][rec["cloths"].index(c)]
            world = ev.matrix_world
            for i, v in enumerate(m.vertices):
                x, y, z = want[i]
                exp = (x, y, z) if mode == "raw" else (x, -z, y)
                co = world @ v.co
                d = max(abs(co[j] - exp[j]) for j in range(3))
                worst = max(worst, d)
                if d > TOLERANCE:
                    print("MISMATCH %s mode %s frame %d vertex %d: blender %s recorded %s" % (
                        c["name"], mode, k, i, tuple(co), exp))
                    ev.to_mesh_clear()
                    return False, worst
            ev.to_mesh_clear()
        print("ok: %s (%s), %d vertices, frames checked up to %d" % (c["name"], mode, mesh_n,
                                                                     n - 1))
        bpy.data.objects.remove(obj)
    return True, worst


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(argv) != 2:
        print("usage: blender -b --python check_pc2.py -- REC.telarrec OUT_DIR")
        sys.exit(2)
    rec = telarrec.read(argv[0])
    print("recording: %d cloths, %d frames at %g fps" % (len(rec["cloths"]), len(rec["frames"]),
                                                         rec["fps"]))
    bpy.ops.wm.read_factory_settings(use_empty=True)
    ok = True
    for mode in ("raw", "y-up"):
        good, worst = check(rec, argv[1], mode)
        print("mode %s: %s, largest difference %.3g m" % (mode, "PASS" if good else "FAIL",
                                                          worst))
        ok = ok and good
    print("BLENDER PC2 CHECK: " + ("PASS" if ok else "FAIL") + " (Blender %s)" %
          bpy.app.version_string)
    sys.exit(0 if ok else 1)


main()
