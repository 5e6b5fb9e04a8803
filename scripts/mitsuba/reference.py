#!/usr/bin/env python3
"""A Mitsuba 3 reference of a lancer scene with the variance of each pixel's mean.

  PY reference.py SCENE.json --out REF.exr [--width 128] [--spp 64] [--passes 16] [--seed 1000]
                  [--round-aperture] [--max-depth D] [--peer ../shared/peers/mitsuba]

Renders the scene converted by lancer_to_mitsuba (integrator lancer_whitted) in --passes
independent passes of --spp samples per pixel (seeds seed, seed + 1, ...; Mitsuba's independent
sampler), and writes the mean of all spp x passes samples as R, G, B and the variance of that
mean (the samples' variance / their number) as variance.R/G/B: the channel names `lancer render
--variance` writes, so `lancer compare --noise-aware` reads both. `lancer:spp` is the number of
samples per pixel (Welch's test takes its degrees of freedom from it). A sidecar REF.json
records the settings and timings.
Exit 3 when the scene has a feature the converter cannot express (the message says which).
"""
import argparse
import json
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import mitsuba_env  # noqa: E402


def render_pass(mi, scene, spp, seed):
    """Per-pixel sums of one pass of `spp` independent samples (float64, shape H x W x 3)."""
    import drjit as dr
    sensor = scene.sensors()[0]
    film = sensor.film()
    width, height = (int(v) for v in film.crop_size())
    n = width * height * spp
    sampler = sensor.sampler().clone()
    sampler.seed(dr.opaque(mi.UInt32, seed), n)
    idx = dr.arange(mi.UInt32, n)
    pixel = idx // spp
    # the box filter (radius 0.5): each sample counts for the pixel it falls in, with weight 1
    pos = (mi.Point2f(mi.Float(pixel % width), mi.Float(pixel // width)) + sampler.next_2d()) \
        / mi.ScalarVector2f(width, height)
    wavelength = sampler.next_1d()
    aperture = sampler.next_2d() if sensor.needs_aperture_sample() else mi.Point2f(0.5)
    ray, ray_weight = sensor.sample_ray(sensor.shutter_open(), wavelength, pos, aperture)
    L, _, _ = scene.integrator().sample(scene, sampler, ray, None, True)
    rgb = L * ray_weight
    values = np.stack([np.array(rgb.x, dtype=np.float64), np.array(rgb.y, dtype=np.float64),
                       np.array(rgb.z, dtype=np.float64)], axis=-1).reshape(height, width, spp, 3)
    return values.sum(axis=2), np.square(values).sum(axis=2), values


def render_reference(mi, scene_path, spp, passes, seed, **convert_args):
    """Mean and variance of the mean of spp * passes independent samples per pixel.

    The samples are summed here in float64 rather than by Mitsuba's film (float32), so that a
    pixel whose samples are all equal (the background) gets exactly that value, as in lancer."""
    import lancer_to_mitsuba as l2m
    scene_dict, notes = l2m.convert(scene_path, spp=spp, seed=seed, **convert_args)
    scene = mi.load_dict(scene_dict)
    total = total_sq = shift = None
    times = []
    for k in range(passes):
        t0 = time.perf_counter()
        s, s2, values = render_pass(mi, scene, spp, seed + k)
        if shift is None:  # sums of squares about a per-pixel shift avoid cancellation
            shift = s / spp
            total, total_sq = np.zeros_like(s), np.zeros_like(s)
        d = values - shift[:, :, None, :]
        total += d.sum(axis=2)
        total_sq += np.square(d).sum(axis=2)
        times.append(time.perf_counter() - t0)
    count = spp * passes
    mean_d = total / count
    var_of_mean = np.maximum(0.0, (total_sq - count * mean_d * mean_d) / (count - 1)) / count
    return shift + mean_d, var_of_mean, notes, times


def write_exr(mi, path, mean, var_of_mean, meta):
    data = np.concatenate([mean, var_of_mean], axis=2).astype(np.float32)
    bmp = mi.Bitmap(np.ascontiguousarray(data), mi.Bitmap.PixelFormat.MultiChannel,
                    ["R", "G", "B", "variance.R", "variance.G", "variance.B"])
    md = bmp.metadata()
    for k, v in meta.items():
        md[k] = str(v)
    tmp = path + ".part.exr"
    bmp.write(tmp)
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scene")
    ap.add_argument("--out", required=True)
    ap.add_argument("--width", type=int)
    ap.add_argument("--height", type=int)
    ap.add_argument("--spp", type=int, default=64, help="samples per pixel of each pass")
    ap.add_argument("--passes", type=int, default=16, help="passes of --spp samples")
    ap.add_argument("--seed", type=int, default=1000)
    ap.add_argument("--max-depth", type=int)
    ap.add_argument("--round-aperture", action="store_true")
    ap.add_argument("--min-weight", type=float, default=1e-4,
                    help="stop paths whose lancer weight falls below this, as lancer does (0: never)")
    ap.add_argument("--lancer", help="the lancer binary: its scenes/ folder is searched for assets, as lancer does")
    ap.add_argument("--variant", default="llvm_ad_rgb")
    ap.add_argument("--peer", help="the Mitsuba peer folder (../shared/peers/mitsuba)")
    a = ap.parse_args()
    if a.passes * a.spp < 2:
        ap.error("needs at least 2 samples per pixel")
    mi = mitsuba_env.load(a.variant, a.peer)
    import lancer_to_mitsuba as l2m
    t0 = time.perf_counter()
    try:
        mean, var, notes, times = render_reference(mi, a.scene, a.spp, a.passes, a.seed, width=a.width, height=a.height,
                                                   max_depth=a.max_depth, round_aperture=a.round_aperture,
                                                   min_weight=a.min_weight, lancer=a.lancer)
    except l2m.Unsupported as e:
        print("not expressible in Mitsuba: %s" % e, file=sys.stderr)
        return 3
    meta = {"lancer:spp": a.spp * a.passes, "mitsuba:spp_per_pass": a.spp, "mitsuba:passes": a.passes,
            "mitsuba:total_spp": a.spp * a.passes, "mitsuba:seed": a.seed, "mitsuba:variant": a.variant,
            "mitsuba:version": mi.__version__, "mitsuba:integrator": "lancer_whitted",
            "mitsuba:min_weight": a.min_weight,
            "mitsuba:scene": os.path.basename(a.scene)}
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    write_exr(mi, a.out, mean, var, meta)
    side = dict(meta, notes=notes, seconds=round(time.perf_counter() - t0, 2),
                first_pass_seconds=round(times[0], 2), median_pass_seconds=round(float(np.median(times)), 2),
                mean_rgb=[float(x) for x in mean.reshape(-1, 3).mean(0)])
    with open(os.path.splitext(a.out)[0] + ".json", "w") as f:
        json.dump(side, f, indent=2)
    print(json.dumps(side))
    return 0


if __name__ == "__main__":
    sys.exit(main())
