#!/usr/bin/env python3
"""A sky for the environment cross-check: an equirectangular EXR (float32 RGB) with a gradient
from a blue zenith to a pale horizon, a dim brown ground below it and a small bright sun.

  PY make_sky.py --out sky.exr [--width 256] [--height 128] [--sun 0.5,0.5,-0.7] [--sun-radius 4]
                 [--sun-radiance 300,280,240]

Texel (i, j) holds the radiance towards the direction of its centre in Mitsuba 3's (and lancer's)
envmap convention: u = (i + 1/2) / width, v = j / (height - 1), direction
(sin 2pi u sin pi v, cos pi v, -cos 2pi u sin pi v): +y up, the image centre towards +z. The sun
is every texel within --sun-radius degrees of --sun (a hard disk; both renderers interpolate the
texels bilinearly). Without --out nothing is written; sky() gives the array.
"""
import argparse
import math
import os
import sys

import numpy as np

ZENITH = np.array([0.12, 0.25, 0.75])
HORIZON = np.array([0.85, 0.9, 1.0])
GROUND = np.array([0.22, 0.17, 0.12])


def directions(width, height):
    """Unit directions of the texel centres, shape (height, width, 3)."""
    u = (np.arange(width) + 0.5) / width
    v = np.arange(height) / (height - 1)
    phi, theta = np.meshgrid(2 * math.pi * u, math.pi * v)
    s = np.sin(theta)
    return np.stack([np.sin(phi) * s, np.cos(theta), -np.cos(phi) * s], axis=-1)


def sky(width=256, height=128, sun=(0.5, 0.5, -0.7), sun_radius_deg=4.0, sun_radiance=(300.0, 280.0, 240.0)):
    """The sky's texels, float32 (height, width, 3)."""
    d = directions(width, height)
    y = d[..., 1:2]
    up = np.clip(y, 0.0, 1.0) ** 0.5  # 0 at the horizon, 1 at the zenith
    img = np.where(y >= 0.0, HORIZON + (ZENITH - HORIZON) * up, GROUND + (HORIZON - GROUND) * np.exp(12.0 * y))
    s = np.asarray(sun, dtype=np.float64)
    s /= np.linalg.norm(s)
    in_sun = d @ s >= math.cos(math.radians(sun_radius_deg))
    img[in_sun] = np.asarray(sun_radiance, dtype=np.float64)
    return img.astype(np.float32), int(in_sun.sum())


def write_exr(mi, path, img):
    """Writes img (float32 H x W x 3) as an RGB EXR through Mitsuba's Bitmap (atomically)."""
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    part = path + ".part.exr"
    mi.Bitmap(img, mi.Bitmap.PixelFormat.RGB).write(part)
    os.replace(part, path)


def _triple(text):
    v = [float(x) for x in text.split(",")]
    if len(v) != 3:
        raise argparse.ArgumentTypeError("expected x,y,z")
    return v


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True)
    ap.add_argument("--width", type=int, default=256)
    ap.add_argument("--height", type=int, default=128)
    ap.add_argument("--sun", type=_triple, default=[0.5, 0.5, -0.7], help="direction towards the sun")
    ap.add_argument("--sun-radius", type=float, default=4.0, help="angular radius in degrees")
    ap.add_argument("--sun-radiance", type=_triple, default=[300.0, 280.0, 240.0])
    ap.add_argument("--peer", help="the Mitsuba peer folder (../shared/peers/mitsuba)")
    a = ap.parse_args()
    if a.width < 2 or a.height < 3:
        ap.error("the image needs at least 2 x 3 texels")
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import mitsuba_env
    mi = mitsuba_env.load("scalar_rgb", a.peer, plugins=False)
    img, n_sun = sky(a.width, a.height, a.sun, a.sun_radius, a.sun_radiance)
    write_exr(mi, a.out, img)
    print("%s: %d x %d, %d sun texels" % (a.out, a.width, a.height, n_sun))
    return 0


if __name__ == "__main__":
    sys.exit(main())
