"""Mitsuba 3 emitters (Python plugins) for the lancer lights Mitsuba's built-ins do not match.

  lancer_spot       a spot light with the glTF KHR_lights_punctual falloff lancer uses,
                    clamp((cos - cos_outer) / (cos_inner - cos_outer), 0, 1)^2 (Mitsuba's `spot`
                    interpolates linearly in angle between beam_width and cutoff_angle)
  lancer_area2      a two-sided area emitter (Mitsuba's `area` emits on the normal's side only):
                    the same radiance from both sides, sampled through the shape's own
                    sample_direction with the |cos| on the light

Call register() once after the variant is set.
"""
import drjit as dr
import mitsuba as mi


class GltfSpot(mi.Emitter):
    def __init__(self, props):
        mi.Emitter.__init__(self, props)
        self.position = mi.Point3f(props.get("position"))
        axis = props.get("direction")
        n = sum(float(axis[i]) ** 2 for i in range(3)) ** 0.5
        self.axis = mi.Vector3f(float(axis[0]) / n, float(axis[1]) / n, float(axis[2]) / n)
        self.intensity = mi.Color3f(props.get("intensity"))
        self.cos_inner = float(props.get("cos_inner", 1.0))
        self.cos_outer = float(props.get("cos_outer", 0.0))
        self.m_flags = mi.EmitterFlags.DeltaPosition

    def sample_direction(self, it, sample, active=True):
        d = self.position - it.p
        dist2 = dr.squared_norm(d)
        dist = dr.sqrt(dist2)
        wi = d / dist
        scale = 1.0 / max(0.001, self.cos_inner - self.cos_outer)
        x = dr.clip((dr.dot(-wi, self.axis) - self.cos_outer) * scale, 0.0, 1.0)
        ds = dr.zeros(mi.DirectionSample3f)
        ds.p = self.position
        ds.d = wi
        ds.dist = dist
        ds.time = it.time
        ds.pdf = 1.0
        ds.delta = True
        return ds, dr.select(mi.Bool(active) & (dist2 > 0.0), self.intensity * (x * x / dist2), 0.0)

    def pdf_direction(self, it, ds, active=True):
        return mi.Float(0.0)

    def eval(self, si, active=True):
        return mi.Color3f(0.0)

    def eval_direction(self, it, ds, active=True):
        return mi.Color3f(0.0)

    def bbox(self):
        return mi.ScalarBoundingBox3f(mi.ScalarPoint3f(self.position.x[0], self.position.y[0], self.position.z[0]))

    def traverse(self, callback):
        pass

    def to_string(self):
        return "LancerGltfSpot[]"


class TwoSidedArea(mi.Emitter):
    def __init__(self, props):
        mi.Emitter.__init__(self, props)
        self.radiance = mi.Color3f(props.get("radiance"))
        self.m_flags = mi.EmitterFlags.Surface

    def eval(self, si, active=True):
        return dr.select(mi.Bool(active), self.radiance, 0.0)

    def sample_direction(self, it, sample, active=True):
        shape = self.get_shape()
        ds = shape.sample_direction(it, sample, active)
        ok = mi.Bool(active) & (ds.pdf > 0.0) & (dr.abs(dr.dot(ds.d, ds.n)) > 0.0)
        # from a point on the shape itself, Mitsuba's sphere returns points next to it with
        # directions of no meaning (the one-sided `area` emitter's cos test drops most of them): a
        # sphere or disk cannot light itself, and no sample may be the reference point
        if not shape.is_mesh() and isinstance(it, mi.SurfaceInteraction3f):
            ok &= it.shape != mi.ShapePtr(shape)
        ok &= ds.dist > 1e-5 * dr.norm(shape.bbox().extents())
        return ds, dr.select(ok, self.radiance / ds.pdf, 0.0)

    def pdf_direction(self, it, ds, active=True):
        return self.get_shape().pdf_direction(it, ds, active)

    def eval_direction(self, it, ds, active=True):
        return dr.select(mi.Bool(active), self.radiance, 0.0)

    def bbox(self):
        return self.get_shape().bbox()

    def traverse(self, callback):
        pass

    def to_string(self):
        return "LancerTwoSidedArea[]"


_registered = False


def register():
    global _registered
    if _registered:
        return
    mi.register_emitter("lancer_spot", lambda p: GltfSpot(p))
    mi.register_emitter("lancer_area2", lambda p: TwoSidedArea(p))
    _registered = True
