#!/usr/bin/env python3
"""The exact expected image mean of scenes/glass-shell.json under lancer's rules, a closed form
neither renderer computed.

  PY glass_shell_exact.py [MAX_DEPTH 8] [MIN_WEIGHT 1e-4] [GRID 2000]

A glass sphere (ior 1.5, radius 1) around a cavity (ior 1, radius 0.9) against a background of
0.5 and nothing diffuse: every path ends by escaping (radiance 0.5) or by being cut, and with
radiance scaled by 1/eta^2 on refraction the image shares (weight x n^2) of the two branches of
a split add up to the parent's. Concentric spheres keep a path's incidence angles fixed (the
impact parameter is b in air and in the cavity, b / 1.5 in the glass), so the whole split tree of
each camera ray is computed exactly: exact unpolarised Fresnel, lancer's depth rule (a hit by a
ray of depth >= MAX_DEPTH spawns nothing) and its min weight (a child whose weight is below
MIN_WEIGHT is not traced). Camera rays through a GRID x GRID midpoint grid of the image plane.
"""
import math
import sys

import numpy as np
R1, R2, N = 1.0, 0.9, 1.5
MAXD, MINW = 8, 1e-4  # lancer's max_depth and min weight (set by main)

def fresnel(cos_i, eta):  # eta = n_t / n_i, unpolarised exact
    sin2_t = (1 - cos_i**2) / eta**2
    tir = sin2_t >= 1
    cos_t = np.sqrt(np.clip(1 - sin2_t, 0, 1))
    rs = (cos_i - eta * cos_t) / (cos_i + eta * cos_t)
    rp = (eta * cos_i - cos_t) / (eta * cos_i + cos_t)
    return np.where(tir, 1.0, 0.5 * (rs**2 + rp**2))

def cosf(s):
    return np.sqrt(np.clip(1 - s**2, 0, 1))

def node(w, state, depth, b, acc):
    """A ray of weight w in `state` (1: glass inward, 2: glass outward, 3: cavity), depth `depth`,
    impact parameter b (in air); adds escaped weight to acc[0], truncated image share to acc[1]."""
    if w.size == 0:
        return
    d = b / N  # impact parameter in glass; in the cavity it is b
    if state == 1:
        hits_inner = d < R2
        # split into those that hit the inner sphere and those that hit the outer from inside
        node_surface(w[hits_inner], "inner_out", depth, b[hits_inner], acc)
        node_surface(w[~hits_inner], "outer_in", depth, b[~hits_inner], acc)
    elif state == 2:
        node_surface(w, "outer_in", depth, b, acc)
    else:
        node_surface(w, "inner_in", depth, b, acc)

def node_surface(w, surf, depth, b, acc):
    if w.size == 0:
        return
    n_cur = {"inner_out": N, "outer_in": N, "inner_in": 1.0, "outer_out": 1.0}[surf]
    if depth >= MAXD:
        acc[1] += (w * n_cur**2).sum()
        return
    d = b / N
    if surf == "outer_out":
        F = fresnel(cosf(b / R1), N); kids = [(F, "escape", 1.0), ((1 - F) / N**2, 1, N)]
    elif surf == "inner_out":
        F = fresnel(cosf(d / R2), 1 / N); kids = [(F, 2, N), ((1 - F) * N**2, 3, 1.0)]
    elif surf == "outer_in":
        F = fresnel(cosf(d / R1), 1 / N); kids = [(F, 1, N), ((1 - F) * N**2, "escape", 1.0)]
    else:  # inner_in: cavity -> glass
        F = fresnel(cosf(b / R2), N); kids = [(F, 3, 1.0), ((1 - F) / N**2, 2, N)]
    for lw, nxt, n_next in kids:
        c = w * lw
        cut = c < MINW
        acc[1] += (c[cut] * n_next**2).sum()
        keep = ~cut & (lw > 0)
        if nxt == "escape":
            acc[0] += c[keep].sum()
        else:
            node(c[keep], nxt, depth + 1, b[keep], acc)

def escaped_share(b):
    """The exact escaped share of camera rays with impact parameters b (array, b < 1)."""
    acc = [0.0, 0.0]
    node_surface(np.ones(1), "outer_out", 0, np.array([b], dtype=np.float64), acc)
    return acc[0]


def main():
    global MAXD, MINW
    MAXD = int(sys.argv[1]) if len(sys.argv) > 1 else 8
    MINW = float(sys.argv[2]) if len(sys.argv) > 2 else 1e-4
    # camera: (0, 0, 4) looking at the origin, fov_y 30, square image; uniform over the image plane
    M = int(sys.argv[3]) if len(sys.argv) > 3 else 2000
    t = math.tan(math.radians(15))
    x = (np.arange(M) + 0.5) / M * 2 * t - t
    X, Y = np.meshgrid(x, x)
    r2 = X**2 + Y**2
    b = (4 * np.sqrt(r2 / (r2 + 1))).ravel()
    hit = b < R1
    acc = [0.0, 0.0]
    node_surface(np.ones(hit.sum()), "outer_out", 0, b[hit], acc)
    escaped = (acc[0] + (~hit).sum()) / b.size
    trunc = acc[1] / b.size
    print("max_depth %d min_weight %g: image mean %.8f (escaped %.8f, truncated %.6f %%, sum %.9f)" % (MAXD, MINW, 0.5 * escaped, escaped, 100 * trunc, escaped + trunc))


if __name__ == "__main__":
    main()
