#!/usr/bin/env python3
"""lancer against Mitsuba 3 (../shared/peers/mitsuba, Whitted integrator, LLVM backend) on the
Cornell scenes and the mesh scene knot.json, measured in one run on the same machine, errors against
the same reference through `lancer compare --json`. Writes a Markdown fragment.

  PY mitsuba_side_by_side.py --lancer build/release/lancer --peer ../shared/peers/mitsuba --scenes-dir scenes \
      --reference cornell=REF.exr --reference cornell-area=REF.exr --reference knot=REF.exr --out DIR --markdown OUT.md

Cornell: the peer's own scene description and `whitted` integrator (bench.py). knot: the Mitsuba
scene is built from lancer's scenes/knot.json by mitsuba_mesh_scene.py (here), rendered with
`lancer_whitted` (the peer's `whitted` ignores the glass's absorbing medium); it also times both
whole processes (lancer render including start-up, load and EXR write; Python + Mitsuba import,
conversion, load, render, EXR write), and lists each repeat's time so the ranges can be stated.
"""
import argparse
import csv
import json
import os
import subprocess
import sys

SCENES = {"cornell": "cornell-whitted", "cornell-area": "cornell-area"}  # lancer scene -> peer scene name
MESH_SCENES = {"knot": [1, 4, 16]}  # lancer scenes converted by mitsuba_mesh_scene.py -> Mitsuba spp
SPP = [1, 4, 16, 64]  # squares: Mitsuba's stratified sampler wants them
LANCER_SPP = [1, 2, 4, 8, 16, 32, 64]  # lancer takes any count: finer steps for the equal-error times
MESH_LANCER_SPP = [1, 2, 4, 8, 16]
HERE = os.path.dirname(os.path.abspath(__file__))


def wall(cmd, env=None):
    """Wall seconds of one whole process."""
    import time
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    return time.perf_counter() - t0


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
    rows = []
    spread = {}  # (scene, renderer, spp) -> (median, max) of the repeats (the table's seconds are the best)
    peer_scenes = [SCENES[s] for s in refs if s in SCENES]
    if peer_scenes:
        subprocess.run([sys.executable, os.path.join(a.peer, "bench.py"), "--out", a.out, "--variant", "llvm_ad_rgb",
                        "--integrators", "whitted", "--scenes", *peer_scenes,
                        "--spp", *[str(s) for s in SPP], "--repeats", str(a.repeats + 1)], check=True)
        with open(os.path.join(a.out, "timings_llvm_ad_rgb.csv")) as f:
            for r in csv.DictReader(f):
                scene = next(k for k, v in SCENES.items() if v == r["scene"])
                rmse, relmse = compare(a.lancer, r["exr"], refs[scene])
                rows.append((scene, "Mitsuba 3.9 LLVM, whitted", int(r["spp"]), float(r["warm_s"]), rmse, relmse))
    for scene in [s for s in refs if s in MESH_SCENES]:
        out = os.path.join(a.out, "mesh-" + scene)
        subprocess.run([sys.executable, os.path.join(HERE, "mitsuba_mesh_scene.py"), "--scene",
                        os.path.join(a.scenes_dir, scene + ".json"), "--lancer", a.lancer, "--peer", a.peer,
                        "--out", out, "--spp", *map(str, MESH_SCENES[scene]), "--repeats", str(a.repeats + 1)], check=True)
        with open(os.path.join(out, "timings_mesh.csv")) as f:
            for r in csv.DictReader(f):
                rmse, relmse = compare(a.lancer, r["exr"], refs[scene])
                who = "Mitsuba 3.9 LLVM, lancer_whitted"
                rows.append((scene, who, int(r["spp"]), float(r["warm_s"]), rmse, relmse))
                spread[(scene, who, int(r["spp"]))] = (float(r["warm_median_s"]), float(r["warm_max_s"]))

    # lancer, right after, same scenes and sample counts; best of the repeats like the peer's warm_s;
    # its default strategy and its fastest one on the area light (see the error-against-time tables)
    variants = [("lancer", []), ("lancer --sampler sobol --light-sampling area", ["--sampler", "sobol", "--light-sampling", "area"])]
    for scene, ref in refs.items():
        for k, (who, extra) in enumerate(variants):
            if scene in MESH_SCENES and k > 0:
                continue  # point lights only: the light-sampling strategy does not apply
            out_csv = os.path.join(a.out, "lancer_%s_%d.csv" % (scene, k))
            spp_list = MESH_LANCER_SPP if scene in MESH_SCENES else LANCER_SPP
            subprocess.run([a.lancer, "bench", os.path.join(a.scenes_dir, scene + ".json"), "--spp", ",".join(map(str, spp_list)),
                            "--repeat", str(a.repeats), "--reference", ref, "--csv", out_csv, "--markdown", os.devnull, *extra],
                           check=True)
            with open(out_csv) as f:
                for r in csv.DictReader(f):
                    rows.append((scene, who, int(r["spp"]), float(r["seconds_min"]), float(r["rmse"]), float(r["relmse"])))
                    spread[(scene, who, int(r["spp"]))] = (float(r["seconds_median"]), float(r["seconds_max"]))

    md = ["| scene | renderer | spp | seconds (best of %d) | median, max | RMSE | relMSE |" % a.repeats,
          "| --- | --- | ---: | ---: | ---: | ---: | ---: |"]
    for scene, who, spp, t, rmse, relmse in sorted(rows, key=lambda r: (r[0], not r[1].startswith("Mitsuba"), r[1], r[2])):
        med = spread.get((scene, who, spp))
        md.append("| %s | %s | %d | %.3f | %s | %.4g | %.4g |" % (scene, who, spp, t, "%.3f, %.3f" % med if med else "–",
                                                                rmse, relmse))
    md.append("")
    # equal-error comparison: the time lancer needs for the error Mitsuba reaches at 16 spp,
    # interpolated in log-log between lancer's measured sample counts
    md.append("| scene | lancer | metric | Mitsuba 16 spp: seconds, error | lancer: seconds at that error (spp) | Mitsuba time / lancer time |")
    md.append("| --- | --- | --- | ---: | ---: | ---: |")
    needed = {}  # mesh scene -> lancer spp reaching Mitsuba's 16-spp relMSE (for the whole-process times)
    for scene in refs:
        mi = [r for r in rows if r[0] == scene and r[1].startswith("Mitsuba") and r[2] == 16]
        if not mi:
            continue
        m = mi[0]
        for who, _ in variants:
            la = sorted([r for r in rows if r[0] == scene and r[1] == who], key=lambda r: r[2])
            if not la:
                continue
            for name, k in (("RMSE", 4), ("relMSE", 5)):
                t = time_at_error(la, k, m[k])
                if t is None:
                    md.append("| %s | %s | %s | %.3f s, %.4g | not reached | – |" % (scene, who, name, m[3], m[k]))
                else:
                    md.append("| %s | %s | %s | %.3f s, %.4g | %.3f s (%.1f spp) | %.2f× |"
                              % (scene, who, name, m[3], m[k], t[0], t[1], m[3] / t[0]))
                    if name == "relMSE" and who == "lancer":
                        needed[scene] = t[1]

    # whole processes on the mesh scenes: lancer's `render` (start-up, OBJ read, BVH build, render at the
    # sample count that reaches Mitsuba's 16-spp relMSE, rounded up, EXR write) against Python + Mitsuba
    # (import, JIT from the kernel cache, conversion, load, 16-spp render, EXR write)
    import math
    whole = []
    for scene in [s for s in refs if s in MESH_SCENES and s in needed]:
        spp = max(1, math.ceil(needed[scene] - 1e-9))
        path = os.path.join(a.scenes_dir, scene + ".json")
        lt = [wall([a.lancer, "render", path, "--spp", str(spp), "-q", "-o", os.path.join(a.out, scene + "_whole.exr")])
              for _ in range(a.repeats)]
        mt = [wall([sys.executable, os.path.join(HERE, "mitsuba_mesh_scene.py"), "--scene", path, "--lancer", a.lancer,
                    "--peer", a.peer, "--out", os.path.join(a.out, "mesh-" + scene), "--once", "16"])
              for _ in range(a.repeats)]
        whole.append((scene, spp, sorted(lt), sorted(mt)))
    if whole:
        md.append("")
        md.append("| scene | whole process | lancer `render` (s, min–max of %d) | Mitsuba 16 spp, Python process (s) | Mitsuba / lancer (median) |"
                  % a.repeats)
        md.append("| --- | --- | ---: | ---: | ---: |")
        for scene, spp, lt, mt in whole:
            md.append("| %s | lancer at %d spp (Mitsuba's 16-spp relMSE) | %.2f–%.2f | %.2f–%.2f | %.2f× |"
                      % (scene, spp, lt[0], lt[-1], mt[0], mt[-1], mt[len(mt) // 2] / lt[len(lt) // 2]))
    with open(a.markdown, "w") as f:
        f.write("\n".join(md) + "\n")


if __name__ == "__main__":
    main()
