#!/usr/bin/env python3
"""lancer against Mitsuba 3 (../shared/peers/mitsuba, Whitted integrator, LLVM backend) on the
Cornell scenes, measured in one run on the same machine, errors against the same reference
through `lancer compare --json`. Writes a Markdown fragment.

  PY mitsuba_side_by_side.py --lancer build/release/lancer --peer ../shared/peers/mitsuba \
      --reference cornell=REF.exr --reference cornell-area=REF.exr --out DIR --markdown OUT.md
"""
import argparse
import csv
import json
import os
import subprocess
import sys

SCENES = {"cornell": "cornell-whitted", "cornell-area": "cornell-area"}  # lancer scene -> peer scene name
SPP = [1, 4, 16, 64]  # squares: Mitsuba's stratified sampler wants them
LANCER_SPP = [1, 2, 4, 8, 16, 32, 64]  # lancer takes any count: finer steps for the equal-error times


def compare(lancer, test, ref):
    r = subprocess.run([lancer, "compare", test, ref, "--json"], capture_output=True, text=True)
    if r.returncode not in (0, 1):
        sys.exit("lancer compare failed: " + r.stderr)
    data = json.loads(r.stdout)
    return data["overall"]["rmse"], data["overall"]["relmse"]


def time_at_error(rows, k, target):
    """(seconds, spp) where lancer's error k crosses target, log-log interpolated; None if never."""
    import math
    for a, b in zip(rows, rows[1:]):
        if a[k] >= target >= b[k] and a[k] > b[k]:
            f = (math.log(a[k]) - math.log(target)) / (math.log(a[k]) - math.log(b[k]))
            return (math.exp(math.log(a[3]) + f * (math.log(b[3]) - math.log(a[3]))),
                    math.exp(math.log(a[2]) + f * (math.log(b[2]) - math.log(a[2]))))
    if rows and rows[0][k] <= target:
        return (rows[0][3], rows[0][2])  # the fewest samples measured already reach it (an upper bound)
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lancer", required=True)
    ap.add_argument("--peer", required=True)
    ap.add_argument("--scenes-dir", required=True)
    ap.add_argument("--reference", action="append", default=[], help="SCENE=REF.exr")
    ap.add_argument("--out", required=True)
    ap.add_argument("--markdown", required=True)
    ap.add_argument("--repeats", type=int, default=3)
    a = ap.parse_args()
    refs = dict(r.split("=", 1) for r in a.reference)
    os.makedirs(a.out, exist_ok=True)

    # Mitsuba: scene loaded once, each spp rendered --repeats times (first = cold, includes the JIT)
    subprocess.run([sys.executable, os.path.join(a.peer, "bench.py"), "--out", a.out, "--variant", "llvm_ad_rgb",
                    "--integrators", "whitted", "--scenes", *[SCENES[s] for s in refs],
                    "--spp", *[str(s) for s in SPP], "--repeats", str(a.repeats + 1)], check=True)
    rows = []
    with open(os.path.join(a.out, "timings_llvm_ad_rgb.csv")) as f:
        for r in csv.DictReader(f):
            scene = next(k for k, v in SCENES.items() if v == r["scene"])
            rmse, relmse = compare(a.lancer, r["exr"], refs[scene])
            rows.append((scene, "Mitsuba 3.9 LLVM, whitted", int(r["spp"]), float(r["warm_s"]), rmse, relmse))

    # lancer, right after, same scenes and sample counts; best of the repeats like the peer's warm_s;
    # its default strategy and its fastest one on the area light (see the error-against-time tables)
    variants = [("lancer", []), ("lancer --sampler sobol --light-sampling area", ["--sampler", "sobol", "--light-sampling", "area"])]
    for scene, ref in refs.items():
        for k, (who, extra) in enumerate(variants):
            out_csv = os.path.join(a.out, "lancer_%s_%d.csv" % (scene, k))
            subprocess.run([a.lancer, "bench", os.path.join(a.scenes_dir, scene + ".json"), "--spp", ",".join(map(str, LANCER_SPP)),
                            "--repeat", str(a.repeats), "--reference", ref, "--csv", out_csv, "--markdown", os.devnull, *extra],
                           check=True)
            with open(out_csv) as f:
                for r in csv.DictReader(f):
                    rows.append((scene, who, int(r["spp"]), float(r["seconds_min"]), float(r["rmse"]), float(r["relmse"])))

    md = ["| scene | renderer | spp | seconds (best of %d) | RMSE | relMSE |" % a.repeats, "| --- | --- | ---: | ---: | ---: | ---: |"]
    for scene, who, spp, t, rmse, relmse in sorted(rows, key=lambda r: (r[0], not r[1].startswith("Mitsuba"), r[1], r[2])):
        md.append("| %s | %s | %d | %.3f | %.4g | %.4g |" % (scene, who, spp, t, rmse, relmse))
    md.append("")
    # equal-error comparison: the time lancer needs for the error Mitsuba reaches at 16 spp,
    # interpolated in log-log between lancer's measured sample counts
    md.append("| scene | lancer | metric | Mitsuba 16 spp: seconds, error | lancer: seconds at that error (spp) | Mitsuba time / lancer time |")
    md.append("| --- | --- | --- | ---: | ---: | ---: |")
    for scene in refs:
        mi = [r for r in rows if r[0] == scene and r[1].startswith("Mitsuba") and r[2] == 16]
        if not mi:
            continue
        m = mi[0]
        for who, _ in variants:
            la = sorted([r for r in rows if r[0] == scene and r[1] == who], key=lambda r: r[2])
            for name, k in (("RMSE", 4), ("relMSE", 5)):
                t = time_at_error(la, k, m[k])
                if t is None:
                    md.append("| %s | %s | %s | %.3f s, %.4g | not reached | – |" % (scene, who, name, m[3], m[k]))
                else:
                    md.append("| %s | %s | %s | %.3f s, %.4g | %.3f s (%.1f spp) | %.2f× |"
                              % (scene, who, name, m[3], m[k], t[0], t[1], m[3] / t[0]))
    with open(a.markdown, "w") as f:
        f.write("\n".join(md) + "\n")


if __name__ == "__main__":
    main()
