#!/usr/bin/env python3
"""Single camera rays into scenes/glass-shell.json: lancer_whitted in Mitsuba against the exact
split tree (glass_shell_exact.py), per impact parameter b.

  PY glass_shell_rays.py [B ...] [--samples N]

Each b: N samples of the ray from (b, 0, 4) along -z; prints Mitsuba's escaped share (radiance /
0.5) with its standard error, the exact share and the z-score. Near b = 0.9 (the critical angle
at the cavity) Mitsuba and the exact tree disagree (docs/mitsuba-crosscheck.md, "Open findings").
"""
import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import glass_shell_exact  # noqa: E402
import mitsuba_env  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("b", nargs="*", type=float, default=[0.3, 0.72, 0.89, 0.899, 0.9001, 0.95])
    ap.add_argument("--samples", type=int, default=1000000)
    ap.add_argument("--peer")
    a = ap.parse_args()
    mi = mitsuba_env.load("llvm_ad_rgb", a.peer)
    import drjit as dr
    import lancer_to_mitsuba as l2m
    d, _ = l2m.convert(os.path.join(HERE, "scenes", "glass-shell.json"), spp=1)
    scene = mi.load_dict(d)
    for b in a.b:
        sampler = mi.load_dict({"type": "independent"})
        sampler.seed(7, a.samples)
        ray = dr.zeros(mi.Ray3f, a.samples)
        ray.o = mi.Point3f(b, 0.0, 4.0)
        ray.d = mi.Vector3f(0, 0, -1)
        ray.maxt = dr.inf
        L, _, _ = scene.integrator().sample(scene, sampler, ray, None, True)
        g = np.array(L.y, dtype=np.float64) / 0.5
        se = g.std() / np.sqrt(a.samples)
        exact = glass_shell_exact.escaped_share(b)
        print("b %.4f: Mitsuba %.6f +- %.6f, exact %.6f, z %.1f" % (b, g.mean(), se, exact, (g.mean() - exact) / se))
    return 0


if __name__ == "__main__":
    sys.exit(main())
