#!/usr/bin/env python3
"""Times Mitsuba 3 (LLVM) on a lancer JSON scene such as scenes/knot.json, for mitsuba_side_by_side.py.

The Mitsuba scene is built from lancer's own scene file by scripts/mitsuba/lancer_to_mitsuba.py (the
cross-check's converter, docs/mitsuba-crosscheck.md has the mapping): the same camera, resolution and
box filter; diffuse (plain `diffuse`, or `lancer_blinn_phong` where the material has a highlight),
mirror (`conductor`, material none, or lancer's Schlick mirror), dielectric with its Beer-Lambert
absorption as an interior `homogeneous` medium (albedo 0, sigma_t = -ln(colour)/distance), the glTF
spot falloff (`lancer_spot`) and point lights (`point`). Integrator: `lancer_whitted`
(scripts/mitsuba/lancer_integrator.py), a Whitted integrator with lancer's expected value; the peer's
`whitted` cannot be used on this scene as it ignores media (the glass absorption) and the background.
Sampler: Mitsuba's `stratified` (as the Cornell bench), spp squares.

  PY mitsuba_mesh_scene.py --scene scenes/knot.json --lancer build/release/lancer --out DIR \
      [--spp 1 4 16 64] [--repeats 4]           # timings: DIR/timings_mesh.csv + EXRs
  PY mitsuba_mesh_scene.py ... --reference N --passes K --out DIR   # mean of K renders of N spp
  PY mitsuba_mesh_scene.py ... --once 16 --out DIR   # one render + EXR (whole-process timing)

Timings follow the peer's bench.py: load_s = conversion (OBJ read in Python) + mi.load_dict,
cold_s = the first render (includes the JIT compile unless ~/.drjit has the kernel), warm_s = best
of the rest, cpu_s = least process CPU time of the rest. Render time excludes the EXR write.
"""
import argparse
import csv
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.normpath(os.path.join(HERE, "..", "mitsuba")))
import mitsuba_env  # noqa: E402 (scripts/mitsuba)


def build(mi, scene_path, lancer, spp, width=None, height=None, sampler="stratified"):
    """(mi.Scene, convert seconds, load_dict seconds, notes)."""
    import lancer_to_mitsuba as l2m
    t0 = time.perf_counter()
    d, notes = l2m.convert(scene_path, width=width, height=height, spp=spp, lancer=lancer)
    t1 = time.perf_counter()
    if sampler != "independent":
        d["sensor"]["sampler"] = {"type": sampler, "sample_count": spp}
        notes = [n for n in notes if not n.startswith("sampler:")] + ["sampler: Mitsuba `%s`" % sampler]
    scene = mi.load_dict(d)
    return scene, t1 - t0, time.perf_counter() - t1, notes


def timed_render(mi, dr, scene, spp, seed):
    c0 = time.process_time()
    t0 = time.perf_counter()
    img = mi.render(scene, spp=spp, seed=seed)
    dr.eval(img)
    dr.sync_thread()
    return img, time.perf_counter() - t0, time.process_time() - c0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scene", required=True)
    ap.add_argument("--lancer", default=None, help="lancer binary (its scenes/ folder holds generated meshes)")
    ap.add_argument("--peer", default=None)
    ap.add_argument("--out", required=True)
    ap.add_argument("--spp", nargs="+", type=int, default=[1, 4, 16, 64])
    ap.add_argument("--repeats", type=int, default=4)
    ap.add_argument("--width", type=int, default=None)
    ap.add_argument("--height", type=int, default=None)
    ap.add_argument("--sampler", default="stratified", choices=["stratified", "independent"])
    ap.add_argument("--reference", type=int, default=0, help="spp per pass of a reference render")
    ap.add_argument("--passes", type=int, default=8)
    ap.add_argument("--once", type=int, default=0, help="one render at this spp, written to OUT/NAME_once.exr")
    a = ap.parse_args()

    mi = mitsuba_env.load("llvm_ad_rgb", peer=a.peer)
    import drjit as dr
    import numpy as np
    os.makedirs(a.out, exist_ok=True)
    name = os.path.splitext(os.path.basename(a.scene))[0]

    if a.once:
        scene, _, _, _ = build(mi, a.scene, a.lancer, a.once, a.width, a.height, a.sampler)
        img, _, _ = timed_render(mi, dr, scene, a.once, 0)
        mi.Bitmap(img).write(os.path.join(a.out, "%s_once.exr" % name))
        return

    if a.reference:
        # independent samples, seeds 1000 + k, mean in float64 (as scripts/mitsuba/reference.py)
        scene, _, _, _ = build(mi, a.scene, a.lancer, a.reference, a.width, a.height, "independent")
        acc = None
        for k in range(a.passes):
            img, t, _ = timed_render(mi, dr, scene, a.reference, 1000 + k)
            x = np.array(img, dtype=np.float64)
            acc = x if acc is None else acc + x
            print("pass %d/%d: %.1f s" % (k + 1, a.passes, t), flush=True)
        out = os.path.join(a.out, "%s_mitsuba_ref%d.exr" % (name, a.reference * a.passes))
        mi.Bitmap((acc / a.passes).astype(np.float32)).write(out)
        print(out)
        return

    rows = []
    for spp in a.spp:
        scene, convert_s, load_s, notes = build(mi, a.scene, a.lancer, spp, a.width, a.height, a.sampler)
        times, cpus = [], []
        img = None
        for _ in range(max(1, a.repeats)):
            img, t, c = timed_render(mi, dr, scene, spp, 0)
            times.append(t)
            cpus.append(c)
        exr = os.path.join(a.out, "%s_mitsuba_%dspp.exr" % (name, spp))
        mi.Bitmap(img).write(exr)
        warm = sorted(times[1:]) if len(times) > 1 else times
        rows.append({"scene": name, "spp": spp, "convert_s": round(convert_s, 3), "load_s": round(load_s, 3),
                     "cold_s": round(times[0], 3), "warm_s": round(warm[0], 3),
                     "warm_median_s": round(warm[len(warm) // 2], 3), "warm_max_s": round(warm[-1], 3),
                     "cpu_s": round(min(cpus[1:]) if len(cpus) > 1 else cpus[0], 3), "exr": exr})
        print(rows[-1], flush=True)
        for n in notes if spp == a.spp[0] else []:
            print("note:", n)
    with open(os.path.join(a.out, "timings_mesh.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


if __name__ == "__main__":
    main()
