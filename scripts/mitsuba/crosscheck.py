#!/usr/bin/env python3
"""lancer against Mitsuba 3, scene by scene, with Welch's t-test (`lancer compare --noise-aware`).

Run it through scripts/mitsuba-crosscheck (which finds the Mitsuba venv). For each scene: lancer
renders it with --variance; reference.py renders the same scene converted for Mitsuba
(lancer_to_mitsuba.py, integrator lancer_whitted) with the variance of each pixel's mean, cached
by the content of the scene (and its meshes), the settings and these scripts; `lancer compare
--noise-aware --json` decides. Prints a Markdown table and writes OUT/results.md and .json.

Exit 0 when no scene shows bias, 1 when one does, 2 on bad arguments.
"""
import argparse
import hashlib
import json
import math
import os
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)
import assets  # noqa: E402

# per scene: lancer samples per pixel, Mitsuba samples per pass and passes, and a variant when
# Mitsuba cannot express the scene as it is (dof: round aperture). The counts balance the two
# renderers' share of the variance against their time (a few minutes each on 2 cores).
SCENES = {
    "cornell": {"spp": 2048, "mitsuba_spp": 64, "passes": 64},
    "cornell-area": {"spp": 1024, "mitsuba_spp": 64, "passes": 64},
    "whitted": {"spp": 1024, "mitsuba_spp": 64, "passes": 64},
    "penumbra": {"spp": 1024, "mitsuba_spp": 64, "passes": 64},
    "glossy": {"spp": 1024, "mitsuba_spp": 64, "passes": 64},
    "dof": {"spp": 2048, "mitsuba_spp": 64, "passes": 64, "variant": {"camera": {"blades": 0}}},
    "knot": {"spp": 1024, "mitsuba_spp": 64, "passes": 32},
    # the knot with every triangle wound against its vertex normals: a mesh with normals has its
    # front where they point, whatever the winding (issue 14, item L), so nothing may change
    "knot-flipped": {"scene": "knot", "spp": 1024, "mitsuba_spp": 64, "passes": 32,
                     "variant": {"flip_winding": True}},
    # the same scene turned as a whole: the image must not change (issue 14, item A: lancer drops
    # the area light of a rectangle whose rotated corners miss its exact-rectangle test)
    "penumbra-rotated": {"scene": "penumbra", "spp": 1024, "mitsuba_spp": 64, "passes": 64,
                         "variant": {"rotate_y": 30}},
    # issue 15: mirror, glass, diffuse and rough metal under a sky with a small bright sun
    # (make_sky.py writes OUT/assets/sky.exr, found through LANCER_ASSET_PATH)
    "env-sky": {"spp": 2048, "mitsuba_spp": 64, "passes": 48, "assets": ["sky.exr"]},
}
DEFAULT = {"spp": 512, "mitsuba_spp": 64, "passes": 32}  # feature scenes and other files


# the scripts a reference depends on (its cache key)
REFERENCE_SOURCES = ["reference.py", "mitsuba_env.py", "lancer_to_mitsuba.py", "lancer_integrator.py",
                     "lancer_bsdfs.py", "lancer_emitters.py", "assets.py"]
FEATURE_SCENES = ["features-uv", "features-lights", "features-glass", "features-pane", "env-sky", "glass-shell"]  # scripts/mitsuba/scenes: converter coverage


def make_assets(mi, names, out):
    """Writes the generated files the scenes `names` need into OUT/assets and puts that folder
    first on LANCER_ASSET_PATH (for lancer, and for the converter through assets.py)."""
    needed = {f for n in names for f in SCENES.get(n, {}).get("assets", [])}
    if not needed:
        return
    import make_sky
    folder = os.path.join(out, "assets")
    for f in sorted(needed):
        if f == "sky.exr":
            img, _ = make_sky.sky()
            make_sky.write_exr(mi, os.path.join(folder, f), img)
        else:
            raise ValueError("no generator for asset %s" % f)
    os.environ["LANCER_ASSET_PATH"] = ":".join([folder] + [d for d in os.environ.get("LANCER_ASSET_PATH", "").split(":") if d])


def scene_path(entry):
    """A scene of the table above, a feature scene, or a path to a lancer JSON scene."""
    if entry.endswith(".json"):
        return os.path.abspath(entry)
    if entry in FEATURE_SCENES:
        return os.path.join(HERE, "scenes", entry + ".json")
    return os.path.join(ROOT, "scenes", SCENES.get(entry, {}).get("scene", entry) + ".json")


def sha_file(path, h=None):
    h = h or hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h


def scene_files(scene_json):
    """The files a resolved scene (variant_scene) names: meshes and the environment image."""
    files = [s["file"] for s in scene_json.get("shapes", []) if "file" in s]
    if "file" in scene_json.get("environment", {}):
        files.append(scene_json["environment"]["file"])
    return files


def flipped_obj(src, out_dir):
    """A copy of OBJ file src with every face's vertex order reversed (cached by content)."""
    digest = sha_file(src).hexdigest()[:16]
    path = os.path.join(out_dir, "%s-flipped-%s.obj" % (os.path.splitext(os.path.basename(src))[0], digest))
    if not os.path.isfile(path):
        os.makedirs(out_dir, exist_ok=True)
        with open(src) as f, open(path + ".part", "w") as g:
            for line in f:
                if line.startswith("f "):
                    v = line.split()[1:]
                    line = "f " + " ".join([v[0]] + v[:0:-1]) + "\n"
                g.write(line)
        os.replace(path + ".part", path)
    return path


def rotate_scene_y(j, degrees):
    """Turns the whole scene by `degrees` about the y axis, written out as a person would: the
    coordinates of cameras, lights, quads, spheres and disks rotated and rounded to 4 decimals;
    boxes and meshes get a rotation appended to their transform."""
    t = math.radians(degrees)
    c, s = math.cos(t), math.sin(t)
    rot = lambda v: [round(c * v[0] + s * v[2], 4), round(v[1], 4), round(-s * v[0] + c * v[2], 4)]
    turn = {"rotate": {"axis": [0, 1, 0], "degrees": degrees}}
    cam = j["camera"]
    for k in ("position", "look_at", "up"):
        if k in cam:
            cam[k] = rot(cam[k])
    for obj in j.get("shapes", []) + j.get("lights", []):
        kind = obj["type"]
        if "transform" in obj or kind in ("box", "mesh"):
            t0 = obj.get("transform")
            obj["transform"] = ([] if t0 is None else t0 if isinstance(t0, list) else [t0]) + [turn]
            continue
        if kind == "quad":
            obj["vertices"] = [rot(v) for v in obj["vertices"]]
        for k in ("position", "look_at", "direction", "center", "normal"):
            if k in obj:
                obj[k] = rot(obj[k])


def variant_scene(src, variant, out_dir, name, lancer):
    """A copy of scene src under out_dir with its files resolved to absolute paths as lancer
    finds them (assets.py; None when one is missing: the renderers then report it) and `variant`
    applied: its keys are merged into the scene's objects, except "flip_winding" (reverse the
    faces of OBJ files) and "rotate_y" (turn the whole scene)."""
    with open(src) as f:
        j = json.load(f)
    variant = variant or {}
    base = os.path.dirname(os.path.abspath(src))
    for obj in j.get("shapes", []) + ([j["environment"]] if "file" in j.get("environment", {}) else []):
        if "file" in obj:
            found = assets.resolve(base, obj["file"], lancer)
            if found is None:
                return src, j
            obj["file"] = found
    for key, value in variant.items():
        if key not in ("flip_winding", "rotate_y"):
            j[key] = dict(j.get(key, {}), **value)
    if "rotate_y" in variant:
        rotate_scene_y(j, variant["rotate_y"])
    for s in j.get("shapes", []):
        if "file" in s and variant.get("flip_winding"):
            s["file"] = flipped_obj(s["file"], out_dir)
    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, name + ".json")
    with open(path, "w") as f:
        json.dump(j, f, indent=1)
    return path, j


def _named_by_basename(j):
    j = json.loads(json.dumps(j))
    for obj in j.get("shapes", []) + [j.get("environment", {})]:
        if "file" in obj:
            obj["file"] = os.path.basename(obj["file"])
    return j


def image_size(scene_json, width):
    r = scene_json.get("render", {})
    return width, max(1, int(round(width * r.get("height", 512) / r.get("width", 512))))


def read_exr(mi, path):
    b = mi.Bitmap(path)
    names = [f.name for f in b.struct_()]
    a = np.array(b, dtype=np.float64)
    return {n: a[:, :, i] for i, n in enumerate(names)}


def binomial_critical_count(n, alpha, p=1e-3):
    """lancer's rule (src/compare/welch_test.cpp): smallest k with P(X >= k) <= p, X ~ B(n, alpha)."""
    tail = 0.0
    for k in range(n, -1, -1):
        log_pmf = (math.lgamma(n + 1) - math.lgamma(k + 1) - math.lgamma(n - k + 1)
                   + k * math.log(alpha) + (n - k) * math.log1p(-alpha))
        tail += math.exp(log_pmf)
        if tail > p:
            return k + 1
    return 0


def _beta_cf(a, b, x):
    tiny = 1e-300
    qab, qap, qam = a + b, a + 1.0, a - 1.0
    c, d = 1.0, 1.0 - qab * x / qap
    d = 1.0 / (d if abs(d) >= tiny else tiny)
    h = d
    for m in range(1, 501):
        m2 = 2 * m
        aa = m * (b - m) * x / ((qam + m2) * (a + m2))
        d = 1.0 + aa * d
        d = 1.0 / (d if abs(d) >= tiny else tiny)
        c = 1.0 + aa / c
        c = c if abs(c) >= tiny else tiny
        h *= d * c
        aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2))
        d = 1.0 + aa * d
        d = 1.0 / (d if abs(d) >= tiny else tiny)
        c = 1.0 + aa / c
        c = c if abs(c) >= tiny else tiny
        h *= d * c
        if abs(d * c - 1.0) < 1e-14:
            break
    return h


def student_t_p(t, nu):
    """Two-sided p-value of Student's t (as lancer's welch_test.cpp)."""
    if not math.isfinite(t):
        return 0.0
    a, b, x = 0.5 * nu, 0.5, nu / (nu + t * t)
    if x <= 0.0:
        return 0.0
    if x >= 1.0:
        return 1.0
    front = math.exp(math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log1p(-x))
    if x < (a + 1.0) / (a + b + 2.0):
        return front * _beta_cf(a, b, x) / a
    return 1.0 - front * _beta_cf(b, a, 1.0 - x) / b


def float_precision(n):
    """The relative rounding bound of a float32 sum of n samples, gamma_n ~ n 2^-24 (lancer's film
    sums in float32): a block mean difference this small is not evidence of bias."""
    return max(n, 16) * 2.0 ** -24


def block_stats(test, ref, n_test, n_ref, alpha, block=8):
    """lancer's block test (src/compare/welch_test.cpp) again, to tell which rejections are
    differences at float precision; and a map of the rejections per channel."""
    out = {"tests": 0, "rejected": 0, "float_tests": 0, "float_rejected": 0}
    resolution = []  # per block: the relative difference the test rejects at alpha (normal approx.)
    z_alpha = {0.01: 2.576, 0.05: 1.960, 0.001: 3.291}.get(alpha, 2.576)
    maps = {}
    for ch in ("R", "G", "B"):
        h, w = test[ch].shape
        rows = []
        for by in range(0, h, block):
            row = ""
            for bx in range(0, w, block):
                sl = (slice(by, by + block), slice(bx, bx + block))
                n = test[ch][sl].size
                m1, m2 = test[ch][sl].mean(), ref[ch][sl].mean()
                v1 = test["variance." + ch][sl].sum() / (n * n)
                v2 = ref["variance." + ch][sl].sum() / (n * n)
                if not np.isfinite(m1 + m2 + v1 + v2):
                    row += "?"
                    continue
                out["tests"] += 1
                if v1 + v2 > 0.0 and abs(m2) > 0.0:
                    resolution.append(z_alpha * math.sqrt(v1 + v2) / abs(m2))
                if v1 + v2 <= 0.0:
                    reject = m1 != m2
                else:
                    t = (m1 - m2) / math.sqrt(v1 + v2)
                    nu1, nu2 = n * (n_test - 1.0), n * (n_ref - 1.0)
                    nu = (v1 + v2) ** 2 / (v1 * v1 / nu1 + v2 * v2 / nu2)
                    reject = student_t_p(t, nu) < alpha
                at_float = abs(m1 - m2) <= float_precision(n_test) * max(abs(m1), abs(m2))
                reject, at_float = bool(reject), bool(at_float)
                out["rejected"] += int(reject)
                out["float_tests"] += int(at_float)
                out["float_rejected"] += int(reject and at_float)
                row += ("f" if at_float else "X") if reject else ("." if v1 + v2 <= 0.0 else " ")
            rows.append(row)
        maps[ch] = rows
    out["resolution"] = float(np.median(resolution)) if resolution else 0.0
    return out, maps


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    return r


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenes", default=",".join(list(SCENES) + FEATURE_SCENES),
                    help="comma-separated names or paths of .json scenes (default: %(default)s)")
    ap.add_argument("--spp", type=int, help="lancer samples per pixel (default: per scene)")
    ap.add_argument("--mitsuba-spp", type=int, help="Mitsuba samples per pass (default 64)")
    ap.add_argument("--passes", type=int, help="Mitsuba passes (default: per scene)")
    ap.add_argument("--quick", type=int, default=1, metavar="Q",
                    help="divide the default sample counts by Q (a rough check: --quick 8 is ~8 times faster)")
    ap.add_argument("--width", type=int, default=128, help="image width; the height keeps the scene's aspect")
    ap.add_argument("--seed", type=int, default=1, help="lancer's seed")
    ap.add_argument("--lancer-args", default="", help="more `lancer render` options, e.g. \"--sampler independent\"")
    ap.add_argument("--lancer", default=os.path.join(ROOT, "build", "release", "lancer"))
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "mitsuba-crosscheck"))
    ap.add_argument("--cache", default=os.path.join(os.path.expanduser("~"), ".cache", "lancer", "mitsuba-references"))
    ap.add_argument("--no-cache", action="store_true", help="render the Mitsuba references again")
    ap.add_argument("--peer", default=os.path.normpath(os.path.join(ROOT, "..", "shared", "peers", "mitsuba")))
    ap.add_argument("--variant", default="llvm_ad_rgb")
    ap.add_argument("--alpha", type=float, default=0.01)
    ap.add_argument("--no-render", action="store_true",
                    help="compare the lancer images already in --out with the cached references (no rendering)")
    ap.add_argument("--table", metavar="JSON,...",
                    help="print the Markdown table of earlier runs' results.json files (no rendering)")
    a = ap.parse_args()
    if a.table:
        rows = []
        for f in a.table.split(","):
            with open(f) as fh:
                rows += json.load(fh)
        print(markdown(rows, a))
        return 0
    names = [s for s in a.scenes.split(",") if s]
    for n in names:
        if not os.path.isfile(scene_path(n)):
            ap.error("no scene %s" % scene_path(n))
    if not os.access(a.lancer, os.X_OK):
        ap.error("no lancer binary at %s (build it first: scripts/build)" % a.lancer)

    import mitsuba_env
    mi = mitsuba_env.load("scalar_rgb", a.peer, plugins=False)  # to read EXRs; reference.py renders
    sources = hashlib.sha256()
    for f in REFERENCE_SOURCES:
        sha_file(os.path.join(HERE, f), sources)
    os.makedirs(a.out, exist_ok=True)
    os.makedirs(a.cache, exist_ok=True)
    make_assets(mi, names, a.out)
    results = []
    for entry in names:
        name = os.path.splitext(os.path.basename(entry))[0]
        cfg = dict(SCENES.get(entry, DEFAULT))
        spp = a.spp or max(16, cfg["spp"] // a.quick)
        m_spp = a.mitsuba_spp or cfg["mitsuba_spp"]
        passes = a.passes or max(2, cfg["passes"] // a.quick)
        src = scene_path(entry)
        path, sj = variant_scene(src, cfg.get("variant"), os.path.join(a.out, "scenes"), name, a.lancer)
        width, height = image_size(sj, a.width)
        row = {"scene": name, "variant": cfg.get("variant"), "width": width, "height": height, "lancer_spp": spp,
               "lancer_args": cfg.get("lancer_args", []) + a.lancer_args.split(),
               "mitsuba_spp": m_spp * passes}

        # the Mitsuba reference, cached
        key = hashlib.sha256()
        # the scene with its files named by their base names (their content is hashed below), so
        # that the same scene rendered into another --out folder finds its reference
        key.update(json.dumps(sj, sort_keys=True).encode() if not scene_files(sj) else
                   json.dumps(_named_by_basename(sj), sort_keys=True).encode())
        for f in scene_files(sj):
            if os.path.isfile(f):
                sha_file(f, key)
        key.update(json.dumps([width, height, m_spp, passes, a.variant, mi.__version__]).encode())
        key.update(sources.digest())
        ref = os.path.join(a.cache, "%s-%s.exr" % (name, key.hexdigest()[:16]))
        t0 = time.perf_counter()
        if a.no_render and not os.path.isfile(ref):
            sys.exit("--no-render: no cached reference %s for %s" % (ref, name))
        if a.no_cache or not os.path.isfile(ref):
            cmd = [sys.executable, os.path.join(HERE, "reference.py"), path, "--out", ref, "--width", str(width),
                   "--height", str(height), "--spp", str(m_spp), "--passes", str(passes), "--variant", a.variant,
                   "--peer", a.peer, "--lancer", a.lancer]
            r = run(cmd)
            if r.returncode == 3:
                row["status"] = "not expressible: " + r.stderr.strip().splitlines()[-1]
                results.append(row)
                print("%s: %s" % (name, row["status"]), file=sys.stderr)
                continue
            if r.returncode != 0:
                sys.exit("reference.py failed for %s:\n%s" % (name, r.stderr[-4000:]))
            row["mitsuba_seconds"] = round(time.perf_counter() - t0, 1)
        else:
            row["mitsuba_seconds"] = "cached"
        side = os.path.splitext(ref)[0] + ".json"
        if os.path.isfile(side):
            with open(side) as f:
                meta = json.load(f)
            row["notes"] = meta.get("notes", [])
            row["reference_seconds"] = meta.get("seconds")

        # lancer
        test = os.path.join(a.out, name + "-lancer.exr")
        t0 = time.perf_counter()
        if a.no_render:
            if not os.path.isfile(test):
                sys.exit("--no-render: no lancer image %s" % test)
            r = subprocess.CompletedProcess([], 0, "", "")
        else:
            r = run([a.lancer, "render", path, "--width", str(width), "--height", str(height), "--spp", str(spp),
                     "--seed", str(a.seed), "--variance", "--progress", "none", "-o", test]
                    + cfg.get("lancer_args", []) + a.lancer_args.split())
        if r.returncode != 0:
            sys.exit("lancer render failed for %s:\n%s" % (name, r.stderr[-4000:]))
        row["lancer_seconds"] = "reused" if a.no_render else round(time.perf_counter() - t0, 1)
        row["ref"] = ref
        row["test"] = test

        # the decision: lancer compare --noise-aware
        r = run([a.lancer, "compare", test, ref, "--noise-aware", "--alpha", str(a.alpha), "--json",
                 "--diff", os.path.join(a.out, name + "-diff.png")])
        if r.returncode not in (0, 1):
            sys.exit("lancer compare failed for %s:\n%s" % (name, r.stderr))
        c = json.loads(r.stdout)
        na = c["noise_aware"]
        row.update({"tests": na["tests"], "rejected": na["rejected"], "critical": na["critical"],
                    "lancer_passed": na["passed"], "relmse": c["overall"]["relmse"]})
        ti, re_ = read_exr(mi, test), read_exr(mi, ref)
        row["mean_ratio"] = [float(ti[ch].mean() / re_[ch].mean()) for ch in ("R", "G", "B")]
        # the image means against their standard error: a global bias far below one block's
        # resolution (pixels equal to float precision left out: they carry no information)
        row["mean_z"] = []
        for ch in ("R", "G", "B"):
            ok = np.isfinite(ti[ch]) & np.isfinite(re_[ch])
            ok &= np.abs(ti[ch] - re_[ch]) > float_precision(spp) * np.maximum(np.abs(ti[ch]), np.abs(re_[ch]))
            var = (ti["variance." + ch][ok] + re_["variance." + ch][ok]).sum()
            diff = (ti[ch][ok] - re_[ch][ok]).sum()
            row["mean_z"].append(float(diff / math.sqrt(var)) if var > 0 else (0.0 if diff == 0 else float("inf")))
        stats, maps = block_stats(ti, re_, spp, m_spp * passes, a.alpha)
        if stats["rejected"] != na["rejected"]:
            print("%s: note: %d rejections here, %d by lancer compare" % (name, stats["rejected"], na["rejected"]),
                  file=sys.stderr)
        row["float_rejected"] = stats["float_rejected"]
        row["resolution"] = stats["resolution"]
        # the decision again without the blocks whose means agree to float precision
        n = stats["tests"] - stats["float_tests"]
        row["rejected_above_float"] = stats["rejected"] - stats["float_rejected"]
        row["critical_above_float"] = binomial_critical_count(n, a.alpha) if n > 0 else 0
        row["above_float_passed"] = bool(row["rejected_above_float"] < row["critical_above_float"])
        row["status"] = ("no bias" if na["passed"] else
                         "no bias above float precision" if row["above_float_passed"] else "BIAS")
        row["maps"] = maps
        results.append(row)
        print("%-13s %s: %d of %d blocks rejected (fails at %d), relMSE %.2e, mean ratio %s (z %s)" % (
            name, row["status"], na["rejected"], na["tests"], na["critical"], row["relmse"],
            " ".join("%.4f" % x for x in row["mean_ratio"]), " ".join("%.1f" % z for z in row["mean_z"])),
            file=sys.stderr)

    md = markdown(results, a)
    print(md)
    with open(os.path.join(a.out, "results.md"), "w") as f:
        f.write(md)
    with open(os.path.join(a.out, "results.json"), "w") as f:
        json.dump(results, f, indent=1)
    return 1 if any(r.get("status") == "BIAS" for r in results) else 0


def markdown(results, a):
    out = ["| scene | image | lancer spp | Mitsuba spp | lancer s | Mitsuba s | blocks rejected (lancer compare) | "
           "binomial decision | of them at float precision | decision without those | resolution | relMSE | "
           "image mean ratio R, G, B (z) |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        if "tests" not in r:
            out.append("| %s | | | | | | %s | | | | | | |" % (r["scene"], r["status"]))
            continue
        name = r["scene"] + (" (variant)" if r.get("variant") else "")
        if r.get("lancer_args"):
            name += " `%s`" % " ".join(r["lancer_args"])
        ms = r.get("mitsuba_seconds")
        ms = "%s" % ms if ms != "cached" else "cached (%s)" % r.get("reference_seconds")
        out.append("| %s | %dx%d | %d | %d | %s | %s | %d of %d (fails at %d) | %s | %d | %d (fails at %d): %s | %.1e | %.2e | %s |" % (
            name, r["width"], r["height"], r["lancer_spp"], r["mitsuba_spp"], r.get("lancer_seconds"), ms,
            r["rejected"], r["tests"], r["critical"],
            "pass" if r["lancer_passed"] else "**fail**", r["float_rejected"], r["rejected_above_float"],
            r["critical_above_float"], "pass" if r["above_float_passed"] else "**fail**", r["resolution"], r["relmse"],
            ", ".join("%.4f" % x for x in r["mean_ratio"]) + " (" + ", ".join("%.1f" % z for z in r["mean_z"]) + ")"))
    out.append("")
    out.append("alpha = %g, 8x8 blocks, lancer seed %d; Mitsuba 3 %s, integrator lancer_whitted." % (
        a.alpha, a.seed, a.variant))
    for r in results:
        if r.get("tests") and r["rejected_above_float"] > r["critical_above_float"] // 2:
            out.append("")
            out.append("%s: rejected 8x8 blocks, channel R (X: rejected, f: rejected but equal to float precision, "
                       ".: zero variance)" % r["scene"])
            out.append("```")
            out.extend(r["maps"]["R"])
            out.append("```")
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    sys.exit(main())
