#!/usr/bin/env python3
"""Checks of the cross-check's own pieces against things they did not compute.

  PY validate.py [--peer ../shared/peers/mitsuba] [--spp 64]

1. Closed forms. lancer scenes (written here, converted by lancer_to_mitsuba) of a diffuse
   plane under one light; for every camera sample, the radiance lancer_whitted returns is
   compared with the closed form at the point the camera ray hits (found by a separate
   ray_intersect): albedo / pi * E with E = I cos / d^2 (point), the glTF spot falloff, E cos
   (directional), and Lambert's polygon formula for one- and two-sided rectangle lights
   (stochastic: per-pixel z-scores against the variance of the mean); under make_sky's sky
   (envmap, turned and scaled), escaping rays against the documented lookup per sample and
   the plane against rho/pi times the irradiance by quadrature.
2. Mitsuba's own `direct` integrator against lancer_whitted on a diffuse scene with a quad and a
   sphere light (same expectation: emission + direct light): per-pixel z-scores.
3. The Python BSDFs: Mitsuba's chi^2 test of sample() against pdf() (mi.chi2), and
   sample weight == eval / pdf.
Exit 0 when every check passes.
"""
import argparse
import json
import math
import os
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import mitsuba_env  # noqa: E402

FAILURES = []


def check(name, ok, detail):
    print("%-58s %s  %s" % (name, "ok  " if ok else "FAIL", detail))
    if not ok:
        FAILURES.append(name)


def write_scene(folder, name, scene):
    path = os.path.join(folder, name + ".json")
    with open(path, "w") as f:
        json.dump(scene, f)
    return path


def plane_scene(lights, albedo=0.5, width=48, size=4.0):
    return {"format": "lancer-scene/1",
            "camera": {"position": [0.3, 3.0, 2.5], "look_at": [0, 0, 0], "fov_y": 50},
            "render": {"width": width, "height": width, "max_depth": 4},
            "materials": {"m": {"type": "diffuse", "albedo": albedo}},
            "shapes": [{"type": "quad", "material": "m",
                        "vertices": [[-size, 0, size], [size, 0, size], [size, 0, -size], [-size, 0, -size]]}],
            "lights": lights}


def samples(mi, scene, spp, seed):
    """(radiance, hit point, hit normal, valid) of every camera sample, pixel-major."""
    import drjit as dr
    sensor = scene.sensors()[0]
    w, h = (int(v) for v in sensor.film().crop_size())
    n = w * h * spp
    sampler = sensor.sampler().clone()
    sampler.seed(seed, n)
    pixel = dr.arange(mi.UInt32, n) // spp
    pos = (mi.Point2f(mi.Float(pixel % w), mi.Float(pixel // w)) + sampler.next_2d()) / mi.ScalarVector2f(w, h)
    ray, _ = sensor.sample_ray(0.0, sampler.next_1d(), pos, mi.Point2f(0.5))
    si = scene.ray_intersect(ray)
    L, _, _ = scene.integrator().sample(scene, sampler, ray, None, True)
    as_np = lambda v: np.stack([np.array(v.x, dtype=np.float64), np.array(v.y, dtype=np.float64),
                                np.array(v.z, dtype=np.float64)], axis=-1)
    return as_np(L), as_np(si.p), as_np(si.n), np.array(si.is_valid()), (h, w)


def lambert_polygon(x, n, verts):
    """Irradiance factor (E / L) at points x (N x 3) with normals n from a polygon (unoccluded)."""
    e = np.zeros(len(x))
    k = len(verts)
    for i in range(k):
        a = verts[i][None, :] - x
        b = verts[(i + 1) % k][None, :] - x
        a /= np.linalg.norm(a, axis=1, keepdims=True)
        b /= np.linalg.norm(b, axis=1, keepdims=True)
        c = np.cross(a, b)
        theta = np.arccos(np.clip(np.sum(a * b, axis=1), -1, 1))
        e += theta * np.sum(c / np.linalg.norm(c, axis=1, keepdims=True) * n, axis=1)
    return 0.5 * np.abs(e)


def zscores(values, expected, shape, spp):
    """Per-pixel z of the mean of values against the mean of expected (both per sample)."""
    h, w = shape
    v = values.reshape(h * w, spp, 3)
    mean = v.mean(axis=1)
    var = v.var(axis=1, ddof=1) / spp
    exp = expected.reshape(h * w, spp, 3).mean(axis=1)
    ok = var > 0
    z = np.zeros_like(mean)
    z[ok] = (mean[ok] - exp[ok]) / np.sqrt(var[ok])
    z[~ok] = np.where(np.abs(mean[~ok] - exp[~ok]) <= 1e-5 * np.abs(exp[~ok]) + 1e-7, 0.0, np.inf)
    return z, (mean.sum() / max(exp.sum(), 1e-30), (mean.sum() - exp.sum()) / math.sqrt(max(var.sum(), 1e-300)))


def z_check(name, z, stats, tail=3.29):
    """Passes when few pixel-channels are beyond `tail` sigma and the image mean agrees (|z| < 4)."""
    ratio, z_mean = stats
    n = z.size
    over = int(np.sum(np.abs(z) > tail))
    allowed = max(3, int(4 * n * 0.001))  # ~0.1 % expected beyond 3.29 sigma
    check(name, over <= allowed and abs(z_mean) < 4.0,
          "%d of %d pixel-channels beyond %.2f sigma (allowed %d), max |z| %.2f; image mean ratio %.5f (z %.2f)"
          % (over, n, tail, allowed, float(np.max(np.abs(z))), ratio, z_mean))


def closed_forms(mi, folder, spp):
    import lancer_to_mitsuba as l2m
    rho = 0.5
    cases = {
        "point": [{"type": "point", "position": [0.4, 1.5, -0.3], "intensity": [2, 3, 4]}],
        "spot": [{"type": "spot", "position": [0.2, 2.0, 0.1], "look_at": [0.5, 0, -0.2], "intensity": [5, 5, 5],
                  "inner_angle": 15, "outer_angle": 35}],
        "directional": [{"type": "directional", "direction": [0.3, -1, 0.5], "irradiance": [1, 0.5, 0.25]}],
    }
    for name, lights in cases.items():
        d, _ = l2m.convert(write_scene(folder, name, plane_scene(lights)), spp=spp)
        L, p, n, valid, shape = samples(mi, mi.load_dict(d), spp, 1)
        l = lights[0]
        if name == "directional":
            wi = -np.array(l["direction"], dtype=np.float64)
            wi /= np.linalg.norm(wi)
            e = np.outer(np.clip(n @ wi, 0, None), l["irradiance"])
        else:
            to = np.array(l["position"]) - p
            d2 = np.sum(to * to, axis=1)
            wi = to / np.sqrt(d2)[:, None]
            falloff = np.ones(len(p))
            if name == "spot":
                axis = np.array(l["look_at"], dtype=np.float64) - np.array(l["position"])
                axis /= np.linalg.norm(axis)
                ci, co = math.cos(math.radians(l["inner_angle"])), math.cos(math.radians(l["outer_angle"]))
                falloff = np.clip((-(wi @ axis) - co) / (ci - co), 0, 1) ** 2
            e = np.outer(np.clip(np.sum(n * wi, axis=1), 0, None) * falloff / d2, l["intensity"])
        expected = np.where(valid[:, None], rho / math.pi * e, 0.0)
        err = np.abs(L - expected) / np.maximum(np.abs(expected), 1e-3)
        check("closed form: %s light, per sample" % name, float(err.max()) < 1e-4,
              "max relative error %.2e over %d samples" % (float(err.max()), len(L)))

    down = [[-0.5, 1.2, -0.4], [0.5, 1.2, -0.4], [0.5, 1.2, 0.6], [-0.5, 1.2, 0.6]]  # front faces down
    up = down[::-1]
    camera = np.array(plane_scene([])["camera"]["position"], dtype=np.float64)
    for label, quad, two in (("one-sided, facing the plane", down, False), ("one-sided, facing away", up, False),
                             ("two-sided, facing away", up, True)):
        lights = [{"type": "quad", "vertices": quad, "radiance": [4, 4, 4], "two_sided": two}]
        d, _ = l2m.convert(write_scene(folder, "quad", plane_scene(lights)), spp=spp, light_samples=1)
        L, p, n, valid, shape = samples(mi, mi.load_dict(d), spp, 2)
        verts = np.array(quad, dtype=np.float64)
        front = np.cross(verts[1] - verts[0], verts[3] - verts[0])
        on_light = valid & (np.abs(p[:, 1] - 1.2) < 1e-4)
        # the plane: Lambert's formula, when the light's emitting side faces it
        lit_plane = two or front[1] < 0
        f = lambert_polygon(p, n, verts) if lit_plane else np.zeros(len(p))
        expected = np.outer(np.where(valid & ~on_light, rho / math.pi * 4.0 * f, 0.0), [1, 1, 1])
        # camera rays that see the light: its radiance on its emitting side(s), black behind
        seen_front = ((camera - p) @ front) > 0
        expected[on_light] = np.where((two | seen_front[on_light])[:, None], 4.0, 0.0)
        z, ratio = zscores(L, expected, shape, spp)
        z_check("closed form: rectangle light, %s (Lambert)" % label, z, ratio)


def sphere_emitter(mi, folder, spp):
    """An emissive diffuse sphere (two-sided emission, lancer's default) over a plane: the plane
    gets E = pi L r^2 cos / d^2 (the sphere is above every point's horizon), the sphere shows L."""
    import lancer_to_mitsuba as l2m
    center, r, emit = np.array([0.2, 0.8, -0.3]), 0.35, np.array([1.0, 2.0, 3.0])
    sc = plane_scene([])
    sc["materials"]["glow"] = {"type": "diffuse", "albedo": 0.5, "emission": emit.tolist()}
    sc["shapes"].append({"type": "sphere", "material": "glow", "center": center.tolist(), "radius": r})
    d, _ = l2m.convert(write_scene(folder, "glow", sc), spp=spp)
    L, p, n, valid, shape = samples(mi, mi.load_dict(d), spp, 5)
    on_sphere = valid & (np.abs(np.linalg.norm(p - center, axis=1) - r) < 1e-4)
    to = center - p
    d2 = np.sum(to * to, axis=1)
    cos = np.clip(np.sum(n * to, axis=1) / np.sqrt(d2), 0, None)
    expected = np.outer(np.where(valid & ~on_sphere, 0.5 / math.pi * math.pi * r * r * cos / d2, 0.0), emit)
    expected[on_sphere] = emit
    err = np.abs(L[on_sphere] - expected[on_sphere]).max()
    check("closed form: an emissive sphere shows its radiance, no more", err < 1e-5,
          "max error %.1e over %d samples" % (err, int(on_sphere.sum())))
    z, stats = zscores(L, expected, shape, spp)
    z_check("closed form: plane lit by an emissive sphere (pi L r^2 cos/d^2)", z, stats)


def envmap_lookup(img, d, corners=False):
    """The documented convention (docs/conventions.md "Environment"), written out here: u =
    atan2(d.x, -d.z) / 2pi in [0, 1), v = acos(d.y) / pi; bilinear with column i at
    u = (i + 1/2) / width (periodic) and row j at v = j / (height - 1). d: N x 3 unit vectors.
    corners=True: the largest of the four texels instead."""
    h, w, _ = img.shape
    u = np.mod(np.arctan2(d[:, 0], -d[:, 2]) / (2 * math.pi), 1.0)
    v = np.arccos(np.clip(d[:, 1], -1, 1)) / math.pi
    x, y = u * w - 0.5, v * (h - 1)
    x0 = np.floor(x)
    y0 = np.minimum(np.floor(y), h - 2)
    fx, fy = (x - x0)[:, None], np.clip(y - y0, 0, 1)[:, None]
    i0, j0 = np.mod(x0.astype(np.int64), w), y0.astype(np.int64)
    i1 = np.mod(i0 + 1, w)
    if corners:
        return np.maximum.reduce([img[j0, i0], img[j0, i1], img[j0 + 1, i0], img[j0 + 1, i1]])
    top = (1 - fx) * img[j0, i0] + fx * img[j0, i1]
    bottom = (1 - fx) * img[j0 + 1, i0] + fx * img[j0 + 1, i1]
    return (1 - fy) * top + fy * bottom


def environment_plane(mi, folder, spp):
    """A diffuse plane alone under make_sky's sky (turned by rotate_y, scaled): camera rays that
    miss see scale * the documented lookup in the turned direction, per sample to float
    precision (Mitsuba's envmap against the convention lancer implements); the plane shows
    rho/pi * E everywhere, E = the integral of L cos over the upper hemisphere by quadrature of
    the bilinear interpolant (stochastic: z-scores)."""
    import lancer_to_mitsuba as l2m
    import make_sky
    rho, scale, turn = 0.5, 1.5, 40.0
    img, _ = make_sky.sky()
    make_sky.write_exr(mi, os.path.join(folder, "sky.exr"), img)
    img = img.astype(np.float64)
    sc = plane_scene([])
    sc["camera"] = {"position": [0.2, 1.0, 3.0], "look_at": [0, 1.1, 0], "fov_y": 70}
    sc["render"]["light_samples"] = 2
    sc["environment"] = {"file": "sky.exr", "scale": scale, "rotate_y": turn}
    d, _ = l2m.convert(write_scene(folder, "sky", sc), spp=spp)
    L, p, n, valid, shape = samples(mi, mi.load_dict(d), spp, 7)
    # the camera rays' directions again (for the misses): the same sampler sequence as samples()
    import drjit as dr
    scene = mi.load_dict(d)
    sensor = scene.sensors()[0]
    w, h = (int(v) for v in sensor.film().crop_size())
    sampler = sensor.sampler().clone()
    sampler.seed(7, w * h * spp)
    pixel = dr.arange(mi.UInt32, w * h * spp) // spp
    pos = (mi.Point2f(mi.Float(pixel % w), mi.Float(pixel // w)) + sampler.next_2d()) / mi.ScalarVector2f(w, h)
    ray, _ = sensor.sample_ray(0.0, sampler.next_1d(), pos, mi.Point2f(0.5))
    dirs = np.stack([np.array(ray.d.x, dtype=np.float64), np.array(ray.d.y, dtype=np.float64),
                     np.array(ray.d.z, dtype=np.float64)], axis=-1)
    t = math.radians(turn)
    c, s_ = math.cos(t), math.sin(t)
    # lancer's to_environment: the inverse of the turn about +y
    env_dirs = np.stack([c * dirs[:, 0] - s_ * dirs[:, 2], dirs[:, 1], s_ * dirs[:, 0] + c * dirs[:, 2]], axis=-1)
    miss = ~valid
    expected_miss = scale * envmap_lookup(img, env_dirs[miss])
    # the tolerance is relative to the largest of the four texels interpolated: at the sun's rim
    # the radiance changes by 300 over one texel, and float32 directions (atan2, acos) put the
    # lookup ~1e-4 texel off there
    corner = envmap_lookup(img, env_dirs[miss], corners=True)
    err = np.abs(L[miss] - expected_miss) / np.maximum(np.maximum(expected_miss, corner), 1e-3)
    check("closed form: envmap seen by escaping rays (the lookup convention)", miss.sum() > 1000 and err.max() < 1e-4,
          "max error %.1e of the texels interpolated, over %d samples" % (float(err.max()), int(miss.sum())))
    # E over the upper hemisphere: midpoint rule on a fine (u, v) grid, d omega = 2 pi^2 sin(pi v) du dv
    nu, nv = 8192, 2048
    u = (np.arange(nu) + 0.5) / nu
    e = np.zeros(3)
    for v0 in range(0, nv, 256):
        v = 0.5 * (np.arange(v0, v0 + 256) + 0.5) / nv
        vv, uu = np.meshgrid(v, u, indexing="ij")
        th, ph = math.pi * vv.ravel(), 2 * math.pi * uu.ravel()
        dd = np.stack([np.sin(ph) * np.sin(th), np.cos(th), -np.cos(ph) * np.sin(th)], axis=-1)
        weight = np.cos(th) * np.sin(th) * 2 * math.pi ** 2 / nu * (0.5 / nv)
        e += (envmap_lookup(img, dd) * weight[:, None]).sum(axis=0)
    e *= scale  # the turn about +y does not change the irradiance of a horizontal plane
    expected = np.where(valid[:, None], rho / math.pi * e[None, :], L)
    z, stats = zscores(L, expected, shape, spp)
    z_check("closed form: plane under the sky, rho/pi * E (quadrature)", z, stats)


def direct_against_mitsuba(mi, folder, spp):
    import lancer_to_mitsuba as l2m
    sc = {"format": "lancer-scene/1",
          "camera": {"position": [0, 1.6, 3.5], "look_at": [0, 0.4, 0], "fov_y": 45},
          "render": {"width": 48, "height": 48, "max_depth": 4},
          "materials": {"floor": {"type": "diffuse", "albedo": {"checker": {"even": 0.8, "odd": 0.2, "scale": 4}}},
                        "box": {"type": "diffuse", "albedo": [0.7, 0.4, 0.2]}},
          "shapes": [{"type": "quad", "material": "floor", "vertices": [[-3, 0, 3], [3, 0, 3], [3, 0, -3], [-3, 0, -3]]},
                     {"type": "box", "material": "box", "min": [-0.3, 0, -0.3], "max": [0.3, 0.6, 0.3],
                      "transform": {"rotate": {"axis": [0, 1, 0], "degrees": 30}}}],
          "lights": [{"type": "quad", "radiance": [6, 6, 5],
                      "vertices": [[-0.6, 1.8, -0.4], [0.2, 1.8, -0.4], [0.2, 1.8, 0.4], [-0.6, 1.8, 0.4]]},
                     {"type": "sphere", "center": [1.0, 0.9, 0.6], "radius": 0.2, "radiance": [10, 8, 6]}]}
    path = write_scene(folder, "direct", sc)
    d, _ = l2m.convert(path, spp=spp)
    ours = samples(mi, mi.load_dict(d), spp, 3)
    d["integrator"] = {"type": "direct", "emitter_samples": 1, "bsdf_samples": 1}
    theirs = samples(mi, mi.load_dict(d), spp, 4)
    h, w = ours[4]
    a = ours[0].reshape(h * w, spp, 3)
    b = theirs[0].reshape(h * w, spp, 3)
    va, vb = a.var(axis=1, ddof=1) / spp, b.var(axis=1, ddof=1) / spp
    ok = va + vb > 0
    z = np.where(ok, (a.mean(axis=1) - b.mean(axis=1)) / np.sqrt(np.where(ok, va + vb, 1)), 0.0)
    z_mean = (a.mean(axis=1).sum() - b.mean(axis=1).sum()) / math.sqrt((va + vb).sum())
    z_check("lancer_whitted against Mitsuba's `direct` (diffuse, 2 area lights)", z, (a.mean() / b.mean(), z_mean))


def bsdf_checks(mi):
    import drjit as dr
    from mitsuba import chi2
    cases = [
        ("lancer_ggx_conductor", {"type": "lancer_ggx_conductor", "reflectance": [1.0, 0.78, 0.34], "alpha": 0.16}),
        ("lancer_ggx_conductor", {"type": "lancer_ggx_conductor", "reflectance": [0.6, 0.6, 0.62], "alpha": 0.0225}),
        ("lancer_ggx_dielectric", {"type": "lancer_ggx_dielectric", "int_ior": 1.5, "ext_ior": 1.0, "alpha": 0.0625}),
        ("lancer_ggx_dielectric", {"type": "lancer_ggx_dielectric", "int_ior": 1.5, "ext_ior": 1.0, "alpha": 0.3}),
        ("lancer_blinn_phong", {"type": "lancer_blinn_phong", "reflectance": {"type": "rgb", "value": [0.5, 0.5, 0.5]},
                                "specular": [0.4, 0.4, 0.4], "exponent": 60}),
    ]
    for name, d in cases:
        for cos_i in (0.9, 0.4, -0.6):
            if cos_i < 0 and name != "lancer_ggx_dielectric":
                continue
            wi = [math.sqrt(1 - cos_i * cos_i), 0.0, cos_i]
            sample_func, pdf_func = chi2.BSDFAdapter(d["type"], d, wi=wi)
            test = chi2.ChiSquareTest(domain=chi2.SphericalDomain(), sample_func=sample_func,
                                      pdf_func=pdf_func, sample_dim=3, ires=16, res=101, sample_count=400000)
            ok = test.run(0.01, test_count=5)
            check("chi2 %s %s cos_i %.1f" % (name, d.get("alpha", d.get("exponent")), cos_i), ok,
                  "p = %.3g" % test.p_value if test.p_value is not None else test.messages.strip()[-200:])
            # weight == eval / pdf on the sampled directions
            bsdf = mi.load_dict(d)
            n = 20000
            sampler = mi.load_dict({"type": "independent"})
            sampler.seed(7, n)
            si = dr.zeros(mi.SurfaceInteraction3f, n)
            si.wi = mi.Vector3f(wi)
            ctx = mi.BSDFContext()
            bs, w = bsdf.sample(ctx, si, sampler.next_1d(), sampler.next_2d())
            f, pdf = bsdf.eval_pdf(ctx, si, bs.wo)
            w_np, f_np, p_np, bp = (np.array(w.x), np.array(f.x), np.array(pdf), np.array(bs.pdf))
            good = (p_np > 1e-3) & (w_np > 0)
            rel = np.abs(w_np[good] - f_np[good] / p_np[good]) / np.maximum(w_np[good], 1e-6)
            relp = np.abs(bp[good] - p_np[good]) / p_np[good]
            check("weight == eval/pdf %s %s cos_i %.1f" % (name, d.get("alpha", d.get("exponent")), cos_i),
                  good.sum() > 100 and rel.max() < 1e-3 and relp.max() < 1e-3,
                  "%d samples, max rel. error weight %.1e, pdf %.1e" % (good.sum(), rel.max(), relp.max()))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--peer")
    ap.add_argument("--spp", type=int, default=256)
    ap.add_argument("--variant", default="llvm_ad_rgb")
    ap.add_argument("--skip-chi2", action="store_true")
    a = ap.parse_args()
    mi = mitsuba_env.load(a.variant, a.peer)
    with tempfile.TemporaryDirectory() as folder:
        closed_forms(mi, folder, a.spp)
        sphere_emitter(mi, folder, a.spp)
        environment_plane(mi, folder, a.spp)
        direct_against_mitsuba(mi, folder, a.spp)
    if not a.skip_chi2:
        bsdf_checks(mi)
    print("%d failed" % len(FAILURES) if FAILURES else "all checks passed")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
