"""lancer's native JSON scenes (`lancer-scene/1`, docs/scene-format.md) as Mitsuba 3 scene dicts.

  import lancer_to_mitsuba as l2m
  scene_dict, notes = l2m.convert("scenes/glossy.json", width=128, spp=64)

The mapping follows src/io/scene_json.cpp (the truth) and docs/mitsuba-crosscheck.md lists it.
Meshes (quads, boxes, inline and OBJ meshes) are built as Mitsuba meshes with lancer's vertex
order, uvs and normals, transforms baked in double precision (a mirroring transform reverses
the winding, as lancer does); spheres and disks stay analytic. Anything Mitsuba cannot express
exactly raises Unsupported, naming the JSON path; `round_aperture=True` accepts a bladed
aperture as a round one (the cross-check then renders lancer with `blades` 0 too).

Mitsuba must be imported with its variant set before convert() is called; register() adds the
Python plugins the dict refers to.
"""
import json
import math
import os

import numpy as np

import assets
import lancer_bsdfs
import lancer_emitters
import lancer_integrator

SMOOTH_ROUGHNESS = 0.01  # lancer: below this a mirror or dielectric is perfectly smooth


class Unsupported(Exception):
    """A scene feature that this converter cannot express exactly in Mitsuba 3."""


def register():
    lancer_bsdfs.register()
    lancer_emitters.register()
    lancer_integrator.register()


# ---------------------------------------------------------------------------------------------
# small helpers (double precision, numpy)

def _vec3(v, default=None):
    if v is None:
        return None if default is None else np.array(default, dtype=np.float64)
    return np.array(v, dtype=np.float64).reshape(3)


def _color(v, default):
    if v is None:
        v = default
    if isinstance(v, (int, float)):
        return [float(v)] * 3
    return [float(x) for x in v]


def _rgb(c):
    return {"type": "rgb", "value": list(c)}


def _normalize(v):
    return v / np.linalg.norm(v)


def _rotation(axis, degrees):
    """glm::rotate's matrix (right-handed, Rodrigues)."""
    a = _normalize(np.asarray(axis, dtype=np.float64))
    t = math.radians(degrees)
    c, s = math.cos(t), math.sin(t)
    x, y, z = a
    return np.array([[c + x * x * (1 - c), x * y * (1 - c) - z * s, x * z * (1 - c) + y * s],
                     [y * x * (1 - c) + z * s, c + y * y * (1 - c), y * z * (1 - c) - x * s],
                     [z * x * (1 - c) - y * s, z * y * (1 - c) + x * s, c + z * z * (1 - c)]])


def _transform_one(t, path):
    m = np.eye(4)
    if "matrix" in t:
        m = np.array(t["matrix"], dtype=np.float64).reshape(4, 4)  # row-major, as written
        return m
    if "translate" in t:
        m[:3, 3] = _vec3(t["translate"])
    if "rotate" in t:
        m[:3, :3] = _rotation(t["rotate"]["axis"], t["rotate"]["degrees"])
    if "scale" in t:
        s = t["scale"]
        s = np.array([s, s, s] if isinstance(s, (int, float)) else s, dtype=np.float64)
        m[:3, :3] = m[:3, :3] @ np.diag(s)
    return m


def read_transform(obj, path):
    """lancer's `transform`: translate * rotate * scale; an array is applied first to last."""
    t = obj.get("transform")
    if t is None:
        return np.eye(4)
    if isinstance(t, list):
        m = np.eye(4)
        for i, one in enumerate(t):
            m = _transform_one(one, "%s.transform[%d]" % (path, i)) @ m
        return m
    return _transform_one(t, path + ".transform")


def _similarity_scale(m):
    """The uniform scale of m's linear part, or None when it is not a similarity."""
    c = [m[:3, i] for i in range(3)]
    lengths = [np.linalg.norm(x) for x in c]
    tol = 1e-9 * max(lengths)
    if max(lengths) - min(lengths) > tol:
        return None
    if abs(c[0] @ c[1]) > tol * lengths[0] or abs(c[0] @ c[2]) > tol * lengths[0] or abs(c[1] @ c[2]) > tol * lengths[1]:
        return None
    return lengths[0]


def orthonormal_basis(n):
    """lancer's (and Mitsuba's) branchless basis around unit n (Duff et al. 2017)."""
    sign = math.copysign(1.0, n[2])
    a = -1.0 / (sign + n[2])
    b = n[0] * n[1] * a
    return (np.array([1.0 + sign * n[0] * n[0] * a, sign * b, -sign * n[0]]),
            np.array([b, sign + n[1] * n[1] * a, -n[1]]))


def _m4(m):
    import mitsuba as mi
    return mi.ScalarTransform4f(m.tolist())


# ---------------------------------------------------------------------------------------------

class Converter:
    def __init__(self, path, width=None, height=None, spp=None, seed=None, max_depth=None,
                 light_samples=None, round_aperture=False, min_weight=1e-4, lancer=None):
        self.path = path
        self.base = os.path.dirname(os.path.abspath(path))
        with open(path) as f:
            self.j = json.load(f)
        if self.j.get("format") != "lancer-scene/1":
            raise Unsupported("%s: format: expected \"lancer-scene/1\"" % path)
        r = self.j.get("render", {})
        self.width = int(width or r.get("width", 512))
        if height:
            self.height = int(height)
        elif width:  # keep the scene's aspect ratio
            self.height = max(1, int(round(self.width * r.get("height", 512) / r.get("width", 512))))
        else:
            self.height = int(r.get("height", 512))
        self.spp = int(spp or r.get("spp", 16))
        self.seed = int(seed if seed is not None else r.get("seed", 0))
        self.max_depth = int(max_depth if max_depth is not None else r.get("max_depth", 8))
        self.light_samples = int(light_samples or r.get("light_samples", 1))
        self.round_aperture = round_aperture
        self.min_weight = float(min_weight)  # lancer's IntegratorOptions::min_weight
        self.lancer = lancer  # the binary: assets are also looked for in its scenes/ folder
        self.notes = []
        self.d = {"type": "scene"}
        self.objs = {}        # OBJ file -> (positions, indices, normals, uvs)
        self.shape_count = 0
        self.dielectrics = []  # (key in d, material name, kind, geometry) for nesting

    def fail(self, where, what):
        raise Unsupported("%s: %s: %s" % (self.path, where, what))

    # -- settings ------------------------------------------------------------------------------
    def render_settings(self):
        r = self.j.get("render", {})
        shutter = r.get("shutter", [0, 0])
        self.shutter_open = float(shutter[0])
        self.moving = float(shutter[1]) > float(shutter[0])
        if r.get("light_sampling", "auto") not in ("solid-angle", "area", "auto"):
            self.fail("render.light_sampling", "unknown strategy")
        self.background = _color(r.get("background"), 0.0)
        f = r.get("filter", {"type": "box"})
        kind = f.get("type", "box")
        if kind == "box":
            if float(f.get("radius", 0.5)) != 0.5:
                self.fail("render.filter.radius", "Mitsuba's box filter is one pixel wide (radius 0.5)")
            rf = {"type": "box"}
        elif kind == "tent":
            rf = {"type": "tent", "radius": float(f.get("radius", 1.0))}
        else:
            # Mitsuba's gaussian is cut at 4 sigma (lancer: 3) and its mitchell has a fixed radius
            self.fail("render.filter.type", "filter \"%s\" has no exact Mitsuba counterpart (box, tent)" % kind)
        self.rfilter = rf
        if r.get("sampler", "sobol") != "independent":
            self.notes.append("sampler: Mitsuba uses `independent` (lancer: %s); the mean does not depend on it"
                              % r.get("sampler", "sobol"))
        self.d["integrator"] = {"type": "lancer_whitted", "max_depth": self.max_depth,
                                "light_samples": self.light_samples,
                                "glossy_samples": int(r.get("glossy_samples", 4)), "min_weight": self.min_weight,
                                "background_r": self.background[0], "background_g": self.background[1],
                                "background_b": self.background[2]}

    def camera(self):
        import mitsuba as mi
        c = self.j["camera"]
        if c.get("type", "perspective") != "perspective":
            self.fail("camera.type", "only perspective cameras")
        if self.moving and "motion" in c:
            self.fail("camera.motion", "motion blur is not converted")
        pos, target = _vec3(c["position"]), _vec3(c["look_at"])
        up = _vec3(c.get("up"), [0, 1, 0])
        sensor = {"type": "perspective", "fov": float(c.get("fov_y", 40.0)), "fov_axis": "y",
                  "near_clip": 1e-3, "far_clip": 1e6,
                  "to_world": mi.ScalarTransform4f().look_at(origin=pos.tolist(), target=target.tolist(), up=up.tolist())}
        aperture = float(c.get("aperture_radius", 0.0))
        if aperture > 0.0:
            blades = int(c.get("blades", 0))
            if blades >= 3:
                if not self.round_aperture:
                    self.fail("camera.blades", "Mitsuba's thin lens is round (use the round-aperture variant)")
                self.notes.append("camera: the %d-blade aperture is rendered round (Mitsuba's thinlens)" % blades)
            forward = _normalize(target - pos)
            focus = float(c.get("focus_distance", 0.0)) or float((target - pos) @ forward)
            sensor.update({"type": "thinlens", "aperture_radius": aperture, "focus_distance": focus})
        sensor["film"] = {"type": "hdrfilm", "width": self.width, "height": self.height, "pixel_format": "rgb",
                          "component_format": "float32", "rfilter": self.rfilter}
        sensor["sampler"] = {"type": "independent", "sample_count": self.spp, "seed": self.seed}
        self.camera_pos = pos
        self.d["sensor"] = sensor

    # -- materials -----------------------------------------------------------------------------
    def albedo_texture(self, m, where, uv):
        """The Mitsuba texture of a diffuse albedo; uv = (a, b, c, d, e, f): u' = a u + b v + c, v' = d u + e v + f,
        the affine map from the shape's Mitsuba uv to lancer's uv."""
        import mitsuba as mi
        a = m.get("albedo", 0.8)
        if isinstance(a, dict):
            ch = a["checker"]
            s = float(ch.get("scale", 1.0))  # lancer: parity of floor(u s) + floor(v s)
            # Mitsuba's checkerboard: 2 x 2 cells per unit of its (transformed) uv, color0 where the
            # parities agree: scale by s/2 after the shape's uv map
            lin = np.array([[uv[0], uv[1], uv[2]], [uv[3], uv[4], uv[5]], [0, 0, 1]], dtype=np.float64)
            t = np.diag([s / 2, s / 2, 1.0]) @ lin
            return {"type": "checkerboard", "color0": _rgb(_color(ch.get("even"), 1.0)),
                    "color1": _rgb(_color(ch.get("odd"), 0.0)), "to_uv": mi.ScalarTransform3f(t.tolist())}
        return _rgb(_color(a, 0.8))

    def bsdf(self, name, uv=(1, 0, 0, 0, 1, 0), dielectric_sides=None):
        """The Mitsuba BSDF of material `name` on a shape whose uv map to lancer's is `uv`."""
        mats = self.j.get("materials", {})
        if name not in mats:
            self.fail("materials", "unknown material \"%s\"" % name)
        m = mats[name]
        where = "materials.%s" % name
        if any(c != 0 for c in _color(m.get("ambient"), 0.0)):
            self.fail(where + ".ambient", "a constant ambient term is not converted")
        kind = m["type"]
        if kind == "diffuse":
            two_sided = bool(m.get("two_sided", True))
            albedo = self.albedo_texture(m, where, uv)
            spec = _color(m.get("specular"), 0.0)
            exponent = float(m.get("exponent", 0.0))
            if exponent > 0.0 and max(spec) > 0.0:
                return {"type": "lancer_blinn_phong", "reflectance": albedo, "specular": spec,
                        "exponent": exponent, "two_sided": two_sided}
            b = {"type": "diffuse", "reflectance": albedo}
            return {"type": "twosided", "bsdf": b} if two_sided else b
        if kind == "mirror":
            f0 = _color(m.get("reflectance"), 1.0)
            roughness = float(m.get("roughness", 0.0))
            if roughness < SMOOTH_ROUGHNESS:
                if f0 == [1.0, 1.0, 1.0]:  # Schlick with F0 = 1 is 1: Mitsuba's own perfect mirror
                    return {"type": "twosided", "bsdf": {"type": "conductor", "material": "none"}}
                return {"type": "lancer_schlick_mirror", "reflectance": f0, "two_sided": True}
            return {"type": "lancer_ggx_conductor", "reflectance": f0, "alpha": max(roughness * roughness, 1e-4),
                    "two_sided": True}
        if kind == "dielectric":
            int_ior, ext_ior = dielectric_sides
            roughness = float(m.get("roughness", 0.0))
            if roughness < SMOOTH_ROUGHNESS:
                return {"type": "dielectric", "int_ior": int_ior, "ext_ior": ext_ior}
            return {"type": "lancer_ggx_dielectric", "int_ior": int_ior, "ext_ior": ext_ior,
                    "alpha": max(roughness * roughness, 1e-4)}
        self.fail(where + ".type", "unknown material type \"%s\"" % kind)

    def emission(self, name):
        m = self.j["materials"][name]
        e = _color(m.get("emission"), 0.0) if m["type"] == "diffuse" else [0.0, 0.0, 0.0]
        if max(e) <= 0.0:
            return None
        two = bool(m.get("two_sided", True))
        return {"type": "lancer_area2" if two else "area", "radiance": _rgb(e) if not two else e}

    # -- geometry ------------------------------------------------------------------------------
    def asset(self, rel, where, what):
        """The file a scene path names, found as lancer finds it (assets.py)."""
        path = assets.resolve(self.base, rel, self.lancer)
        if path is None:
            self.fail(where, "%s \"%s\" not found (next to the scene, in LANCER_ASSET_PATH or in scenes/ next to "
                             "the lancer binary)" % (what, rel))
        return path

    def obj_mesh(self, rel, where):
        import mitsuba as mi
        path = self.asset(rel, where + ".file", "OBJ file")
        if path in self.objs:
            return self.objs[path]
        with open(path, "rb") as f:
            data = f.read()
        has_normals = data.startswith(b"vn ") or b"\nvn " in data
        mesh = mi.load_dict({"type": "obj", "filename": path, "face_normals": not has_normals,
                             "flip_tex_coords": False})
        p = mi.traverse(mesh)
        P = np.array(p["vertex_positions"], dtype=np.float64).reshape(-1, 3)
        F = np.array(p["faces"], dtype=np.int64).reshape(-1, 3)
        N = np.array(p["vertex_normals"], dtype=np.float64).reshape(-1, 3) if mesh.has_vertex_normals() else None
        UV = np.array(p["vertex_texcoords"], dtype=np.float64).reshape(-1, 2) if mesh.has_vertex_texcoords() else None
        self.objs[path] = (P, F, N, UV)
        return self.objs[path]

    def add_mesh(self, key, P, F, N, UV, m, bsdf, emitter=None, interior=None, exterior=None):
        """A Mitsuba mesh from object-space arrays placed by m (4x4, baked in double precision)."""
        import mitsuba as mi
        Pw = P @ m[:3, :3].T + m[:3, 3]
        F = np.array(F, dtype=np.int64)
        if np.linalg.det(m[:3, :3]) < 0.0:
            F = F[:, [0, 2, 1]]  # keep the author's front side, as lancer does
        Nw = None
        if N is not None:
            Nw = N @ np.linalg.inv(m[:3, :3])
            length = np.linalg.norm(Nw, axis=1, keepdims=True)
            Nw = np.where(length > 0, Nw / np.maximum(length, 1e-300), 0.0)
            # Mitsuba's BSDFs take the side from the shading normal, its media (and emitters' area
            # pdfs) from the winding: faces whose winding disagrees with their vertex normals are
            # turned to the normals' side, which is where lancer puts a face's front when the mesh
            # has vertex normals (docs/conventions.md "Sides"; issue 14, item L; pbrt-v4 alike)
            ng = np.cross(Pw[F[:, 1]] - Pw[F[:, 0]], Pw[F[:, 2]] - Pw[F[:, 0]])
            against = np.sum(ng * Nw[F].sum(axis=1), axis=1) < 0.0
            if against.any():
                F = np.where(against[:, None], F[:, [0, 2, 1]], F)
                self.notes.append("%s: %d of %d triangles wound against their vertex normals: turned to the normals' side"
                                  % (key, int(against.sum()), len(F)))
        if UV is None:
            UV = np.zeros((len(P), 2))  # lancer: uv (0, 0) on meshes without texture coordinates
        props = mi.Properties("mesh")
        props["bsdf"] = mi.load_dict(bsdf)
        if emitter is not None:
            props["emitter"] = mi.load_dict(emitter)
        if interior is not None:
            props["interior"] = interior
        if exterior is not None:
            props["exterior"] = exterior
        mesh = mi.Mesh(key, len(Pw), len(F), props=props, has_vertex_normals=Nw is not None, has_vertex_texcoords=True)
        p = mi.traverse(mesh)
        p["vertex_positions"] = mi.Float(Pw.astype(np.float32).ravel())
        p["faces"] = mi.UInt32(F.astype(np.uint32).ravel())
        if Nw is not None:
            p["vertex_normals"] = mi.Float(Nw.astype(np.float32).ravel())
        p["vertex_texcoords"] = mi.Float(UV.astype(np.float32).ravel())
        p.update()
        self.d[key] = mesh
        return Pw

    def key(self, prefix, name):
        self.shape_count += 1
        safe = "".join(ch if ch.isalnum() else "_" for ch in (name or ""))
        return "%s%03d_%s" % (prefix, self.shape_count, safe)

    def shape_transform(self, s, where):
        if "motion" in s:
            if self.moving:
                self.fail(where + ".motion", "motion blur is not converted")
            # shutter closed: the pose at the shutter's opening time
            keys = s["motion"]
            k = keys[0]
            for a, b in zip(keys, keys[1:]):
                if a["time"] <= self.shutter_open <= b["time"] and self.shutter_open != a["time"]:
                    self.fail(where + ".motion", "a pose between keys is not converted")
            if self.shutter_open >= keys[-1]["time"]:
                k = keys[-1]
            return _transform_one({x: k[x] for x in ("translate", "rotate", "scale") if x in k}, where)
        return read_transform(s, where)

    def sphere(self, key, center, radius, m, where, bsdf_for, emitter=None, media=(None, None)):
        """lancer's sphere uv: u = 0.5 + atan2(n.z, n.x) / 2pi, v = acos(n.y) / pi (world normal).
        Mitsuba's: u = atan2(l.y, l.x) / 2pi, v = acos(l.z) / pi in the sphere's local frame; with
        local x = -x, y = -z, z = -y (a rotation) u agrees and v' = 1 - v."""
        import mitsuba as mi
        scale = _similarity_scale(m)
        if scale is None:
            self.fail(where, "a sphere under a non-uniform scale (an ellipsoid) is not converted")
        c = m[:3, :3] @ center + m[:3, 3]
        r = radius * scale
        frame = np.array([[-1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, -1.0, 0.0]]).T  # columns: local axes
        to_world = np.eye(4)
        to_world[:3, :3] = frame * r
        to_world[:3, 3] = c
        d = {"type": "sphere", "to_world": _m4(to_world), "bsdf": bsdf_for((1, 0, 0, 0, -1, 1))}
        if emitter is not None:
            d["emitter"] = emitter
        if media[0] is not None:
            d["interior"] = media[0]
        if media[1] is not None:
            d["exterior"] = media[1]
        self.d[key] = d
        return c, r

    def disk(self, key, center, normal, radius, m, where, bsdf_for, emitter=None):
        """lancer's disk uv: (r / R, phi / 2pi) around orthonormal_basis(normal), as Mitsuba's with
        to_world = [R t, R b, n, c]; under a non-similarity transform lancer computes it in object space."""
        n = _normalize(normal)
        scale = _similarity_scale(m)
        if scale is not None:
            nw = _normalize(np.linalg.inv(m[:3, :3]).T @ n)
            t, b = orthonormal_basis(nw)
            r = radius * scale
            to_world = np.eye(4)
            to_world[:3, 0], to_world[:3, 1], to_world[:3, 2] = r * t, r * b, nw
            to_world[:3, 3] = m[:3, :3] @ center + m[:3, 3]
        else:
            t, b = orthonormal_basis(n)
            local = np.eye(4)
            local[:3, 0], local[:3, 1], local[:3, 2], local[:3, 3] = radius * t, radius * b, n, center
            to_world = m @ local
        d = {"type": "disk", "to_world": _m4(to_world), "bsdf": bsdf_for((1, 0, 0, 0, 1, 0))}
        if emitter is not None:
            d["emitter"] = emitter
        self.d[key] = d

    # -- shapes and lights ---------------------------------------------------------------------
    def shapes(self):
        for i, s in enumerate(self.j.get("shapes", [])):
            where = "shapes[%d]" % i
            kind = s["type"]
            mat = s.get("material")
            m = self.shape_transform(s, where)
            key = self.key("shape", s.get("name"))
            mdef = self.j.get("materials", {}).get(mat, {})
            if mdef.get("type") == "dielectric":
                self.dielectrics.append((key, mat, kind, s, m, where))
                continue
            emitter = self.emission(mat)
            bsdf_for = lambda uv, mat=mat: self.bsdf(mat, uv)
            if kind == "sphere":
                self.sphere(key, _vec3(s.get("center"), [0, 0, 0]), float(s.get("radius", 1.0)), m, where, bsdf_for, emitter)
            elif kind == "disk":
                self.disk(key, _vec3(s.get("center"), [0, 0, 0]), _vec3(s.get("normal"), [0, 0, 1]),
                          float(s.get("radius", 1.0)), m, where, bsdf_for, emitter)
            elif kind in ("quad", "box", "mesh"):
                P, F, N, UV = self.mesh_arrays(s, where)
                self.add_mesh(key, P, F, N, UV, m, bsdf_for((1, 0, 0, 0, 1, 0)), emitter)
            else:
                self.fail(where + ".type", "shape type \"%s\" is not converted" % kind)
        self.place_dielectrics()

    def mesh_arrays(self, s, where):
        kind = s["type"]
        if kind == "quad":
            P = np.array(s["vertices"], dtype=np.float64)
            return P, np.array([[0, 1, 2], [0, 2, 3]]), None, np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=np.float64)
        if kind == "box":
            lo, hi = _vec3(s["min"]), _vec3(s["max"])
            P = np.array([[hi[0] if i & 1 else lo[0], hi[1] if i & 2 else lo[1], hi[2] if i & 4 else lo[2]]
                          for i in range(8)])
            faces = [(0, 4, 6, 2), (1, 3, 7, 5), (0, 1, 5, 4), (2, 6, 7, 3), (0, 2, 3, 1), (4, 5, 7, 6)]
            F = np.array([t for a, b, c, d in faces for t in ((a, b, c), (a, c, d))])
            return P, F, None, None
        if "file" in s:
            return self.obj_mesh(s["file"], where)
        P = np.array(s["positions"], dtype=np.float64).reshape(-1, 3)
        F = np.array(s["indices"], dtype=np.int64).reshape(-1, 3)
        N = np.array(s["normals"], dtype=np.float64).reshape(-1, 3) if "normals" in s else None
        if "motion_positions" in s and self.moving:
            self.fail(where + ".motion_positions", "vertex motion is not converted")
        return P, F, N, None

    def place_dielectrics(self):
        """Nested dielectrics (docs/conventions.md, Media): a dielectric inside another one gets the
        outer one's IOR (and medium) outside, when its priority is at least the outer one's; a
        lower-priority one changes no medium (lancer passes the ray on unbent: Mitsuba's `null`).
        Containment is decided for spheres (in spheres) and meshes (all vertices in a sphere);
        other overlaps of dielectric bounds are not converted."""
        import mitsuba as mi
        mats = self.j["materials"]
        items = []
        for key, mat, kind, s, m, where in self.dielectrics:
            it = {"key": key, "mat": mat, "kind": kind, "s": s, "m": m, "where": where,
                  "ior": float(mats[mat].get("ior", 1.5)), "priority": int(mats[mat].get("priority", 0))}
            if kind == "sphere":
                scale = _similarity_scale(m)
                if scale is None:
                    self.fail(where, "an ellipsoid is not converted")
                it["center"] = m[:3, :3] @ _vec3(s.get("center"), [0, 0, 0]) + m[:3, 3]
                it["radius"] = float(s.get("radius", 1.0)) * scale
                lo, hi = it["center"] - it["radius"], it["center"] + it["radius"]
            elif kind in ("quad", "box", "mesh"):
                P, F, N, UV = self.mesh_arrays(s, where)
                it["arrays"] = (P, F, N, UV)
                Pw = P @ m[:3, :3].T + m[:3, 3]
                it["points"] = Pw
                lo, hi = Pw.min(axis=0), Pw.max(axis=0)
            else:
                self.fail(where + ".type", "a dielectric %s is not converted" % kind)
            it["bounds"] = (lo, hi)
            absorption = mats[mat].get("absorption")
            it["sigma"] = None
            if absorption is not None:
                col = _color(absorption.get("color"), 1.0)
                dist = float(absorption.get("distance", 1.0))
                it["sigma"] = [-math.log(c) / dist for c in col]
            items.append(it)

        def inside(a, b):  # a entirely inside sphere b
            if b["kind"] != "sphere" or a is b:
                return False
            if a["kind"] == "sphere":
                return np.linalg.norm(a["center"] - b["center"]) + a["radius"] <= b["radius"]
            return bool(np.all(np.linalg.norm(a["points"] - b["center"], axis=1) <= b["radius"]))

        for a in items:
            outer = [b for b in items if inside(a, b)]
            a["container"] = min(outer, key=lambda b: b["radius"]) if outer else None
            for b in items:
                if b is a or inside(a, b) or inside(b, a):
                    continue
                (alo, ahi), (blo, bhi) = a["bounds"], b["bounds"]
                if np.all(alo <= bhi) and np.all(blo <= ahi):
                    self.fail(a["where"], "overlapping dielectrics (other than nested spheres) are not converted")
            if self.camera_inside(a):
                self.fail(a["where"], "a camera inside a dielectric is not converted")

        media = {}
        for a in items:
            if a["sigma"] is not None:
                # Mitsuba reads sigma_t as an RGB in [0, 1]: the largest component goes into `scale`
                top = max(a["sigma"])
                media[a["key"]] = mi.load_dict({"type": "homogeneous", "scale": top,
                                                "sigma_t": _rgb([x / top for x in a["sigma"]]),
                                                "albedo": _rgb([0.0, 0.0, 0.0])})
        for a in items:
            # the medium around a: the innermost container that is a real medium there
            c = a["container"]
            while c is not None and c.get("null"):
                c = c["container"]
            a["null"] = c is not None and a["priority"] < c["priority"]
            a["outside"] = c
        for a in items:
            where, c = a["where"], a["outside"]
            if a["null"]:
                bsdf = {"type": "null"}
                interior = exterior = None
                self.notes.append("%s: inside a dielectric of higher priority: passes rays on (null)" % where)
            else:
                ext_ior = c["ior"] if c is not None else 1.0
                bsdf = self.bsdf(a["mat"], dielectric_sides=(a["ior"], ext_ior))
                interior = media.get(a["key"])
                exterior = media.get(c["key"]) if c is not None else None
                if c is not None:
                    self.notes.append("%s: nested in %s: int_ior %g, ext_ior %g" % (where, c["where"], a["ior"], ext_ior))
            if a["kind"] == "sphere":
                self.sphere(a["key"], a["center"], a["radius"], np.eye(4), where, lambda uv, b=bsdf: b,
                            media=(interior, exterior))
            else:
                P, F, N, UV = a["arrays"]
                self.add_mesh(a["key"], P, F, N, UV, a["m"], bsdf, interior=interior, exterior=exterior)

    def camera_inside(self, a):
        if a["kind"] == "sphere":
            return np.linalg.norm(self.camera_pos - a["center"]) < a["radius"]
        lo, hi = a["bounds"]
        return bool(np.all(self.camera_pos >= lo) and np.all(self.camera_pos <= hi)) and a["kind"] != "quad"

    def lights(self):
        black = {"type": "diffuse", "reflectance": _rgb([0.0, 0.0, 0.0])}
        for i, l in enumerate(self.j.get("lights", [])):
            where = "lights[%d]" % i
            kind = l["type"]
            key = self.key("light", l.get("name"))
            if kind == "point":
                self.d[key] = {"type": "point", "position": _vec3(l["position"]).tolist(),
                               "intensity": _rgb(_color(l.get("intensity"), 1.0))}
            elif kind == "spot":
                pos = _vec3(l["position"])
                axis = _vec3(l["look_at"]) - pos if "look_at" in l else _vec3(l["direction"])
                self.d[key] = {"type": "lancer_spot", "position": pos.tolist(), "direction": _normalize(axis).tolist(),
                               "intensity": _color(l.get("intensity"), 1.0),
                               "cos_inner": math.cos(math.radians(float(l.get("inner_angle", 0.0)))),
                               "cos_outer": math.cos(math.radians(float(l.get("outer_angle", 30.0))))}
            elif kind == "directional":
                self.d[key] = {"type": "directional", "direction": _normalize(_vec3(l["direction"])).tolist(),
                               "irradiance": _rgb(_color(l.get("irradiance"), 1.0))}
            elif kind in ("quad", "disk", "sphere"):
                radiance = _color(l.get("radiance"), 1.0)
                two = bool(l.get("two_sided", False))
                emitter = {"type": "lancer_area2", "radiance": radiance} if two else {"type": "area", "radiance": _rgb(radiance)}
                m = read_transform(l, where)
                bsdf_for = lambda uv: dict(black)
                if kind == "quad":
                    P = np.array(l["vertices"], dtype=np.float64)
                    self.add_mesh(key, P, np.array([[0, 1, 2], [0, 2, 3]]), None,
                                  np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=np.float64), m, black, emitter)
                elif kind == "disk":
                    self.disk(key, _vec3(l.get("center"), [0, 0, 0]), _vec3(l.get("normal"), [0, -1, 0]),
                              float(l.get("radius", 1.0)), m, where, bsdf_for, emitter)
                else:
                    self.sphere(key, _vec3(l.get("center"), [0, 0, 0]), float(l.get("radius", 1.0)), m, where, bsdf_for,
                                emitter)
            else:
                self.fail(where + ".type", "light type \"%s\" is not converted" % kind)

    def environment(self):
        """lancer's `environment` {"file", "radiance", "scale", "rotate_y"} as Mitsuba's `envmap`
        (the same convention: +y up, u = atan2(d.x, -d.z) / 2pi, v = acos(d.y) / pi, bilinear with
        column i at u = (i + 1/2) / width, row j at v = j / (height - 1)) or `constant` emitter:
        seen by escaping rays (with MIS after glossy lobes) and sampled for direct light."""
        import mitsuba as mi
        e = self.j.get("environment")
        if e is None:
            return
        unknown = set(e) - {"file", "radiance", "scale", "rotate_y"}
        if unknown:
            self.fail("environment." + sorted(unknown)[0], "unknown key")
        scale = float(e.get("scale", 1.0))
        # lancer: to_world(d) = (c x + s z, y, -s x + c z), a right-handed turn about +y, as Mitsuba's rotate
        rot = mi.ScalarTransform4f().rotate([0, 1, 0], float(e.get("rotate_y", 0.0)))
        if "file" in e:
            factor = _color(e.get("radiance"), 1.0)
            if len(set(factor)) != 1:
                self.fail("environment.radiance", "a coloured factor on an image (Mitsuba's envmap scale is one number)")
            path = self.asset(e["file"], "environment.file", "environment image")
            self.d["environment"] = {"type": "envmap", "filename": path, "scale": scale * factor[0], "to_world": rot}
        else:
            self.d["environment"] = {"type": "constant",
                                     "radiance": _rgb([scale * c for c in _color(e.get("radiance"), 1.0)])}

    def run(self):
        self.render_settings()
        self.camera()
        self.shapes()
        self.lights()
        self.environment()
        return self.d, self.notes


def convert(path, **kwargs):
    """(Mitsuba scene dict, notes) for lancer scene file `path`; raises Unsupported."""
    return Converter(path, **kwargs).run()
