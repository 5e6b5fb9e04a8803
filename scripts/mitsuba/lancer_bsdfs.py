"""Mitsuba 3 BSDFs (Python plugins) for the lancer materials Mitsuba has no exact built-in for.

Each one follows lancer's model (docs/conventions.md, src/render/whitted_integrator.cpp) and
Mitsuba's BSDF interface: `eval` returns f * cos(theta_o), `sample` returns the weight
f * cos / pdf, directions in the local shading frame, si.wi = lancer's wo (towards the viewer).

  lancer_schlick_mirror   smooth mirror, reflectance = Schlick(F0, cos)         (delta)
  lancer_ggx_conductor    rough mirror: GGX, height-correlated Smith G2, Schlick F with coloured F0
  lancer_ggx_dielectric   rough glass: Walter et al. 2007 with the height-correlated G2
  lancer_blinn_phong      Lambert + normalised Blinn-Phong highlight (lancer's diffuse with
                          `specular`/`exponent`); the integrator gives it direct light only

Where they differ from Mitsuba's built-ins (roughconductor / roughdielectric use the separable
G1(wi) G1(wo) and the complex-IOR or exact Fresnel): lancer uses Smith's height-correlated
G2 = 1 / (1 + Lambda(wi) + Lambda(wo)) and Schlick's Fresnel for metals. The GGX distribution,
its visible-normal sampling and G1 are Mitsuba's own (mi.MicrofacetDistribution); Lambda is
recovered from G1 as 1/G1 - 1. Rough transmission follows the radiance convention (scaled by
1/eta^2) that Mitsuba's dielectrics and lancer (since issue 14, item I) share.

Call register() once after the variant is set.
"""
import drjit as dr
import mitsuba as mi


def _schlick(f0, cos_theta):
    m = 1.0 - dr.clip(cos_theta, 0.0, 1.0)
    m2 = m * m
    return f0 + (1.0 - f0) * (m2 * m2 * m)


def _two_sided_frame(wi, wo, two_sided):
    """Flips both directions to the upper hemisphere when wi arrives from below (two-sided)."""
    if not two_sided:
        return wi, wo
    flip = mi.Frame3f.cos_theta(wi) < 0.0
    s = dr.select(flip, -1.0, 1.0)
    return mi.Vector3f(wi.x, wi.y, wi.z * s), mi.Vector3f(wo.x, wo.y, wo.z * s)


def _unflip(wi, w, two_sided):
    if not two_sided:
        return w
    s = dr.select(mi.Frame3f.cos_theta(wi) < 0.0, -1.0, 1.0)
    return mi.Vector3f(w.x, w.y, w.z * s)


def _g2(distr, wi, wo):
    """Height-correlated Smith masking-shadowing from Mitsuba's G1 (directions with |cos| > 0)."""
    n = mi.Vector3f(0.0, 0.0, 1.0)
    up_i = mi.Vector3f(wi.x, wi.y, dr.abs(wi.z))
    up_o = mi.Vector3f(wo.x, wo.y, dr.abs(wo.z))
    lam_i = dr.rcp(distr.smith_g1(up_i, n)) - 1.0
    lam_o = dr.rcp(distr.smith_g1(up_o, n)) - 1.0
    return dr.rcp(1.0 + lam_i + lam_o)


def _g1(distr, w):
    return distr.smith_g1(mi.Vector3f(w.x, w.y, dr.abs(w.z)), mi.Vector3f(0.0, 0.0, 1.0))


def _color(props, name, default):
    if props.has_property(name):
        v = props.get(name)
        if isinstance(v, (int, float)):
            return mi.Color3f(float(v))
        return mi.Color3f(v)
    return mi.Color3f(default)


def _sides(two_sided):
    return mi.BSDFFlags.FrontSide | mi.BSDFFlags.BackSide if two_sided else mi.BSDFFlags.FrontSide


class SchlickMirror(mi.BSDF):
    """A perfect mirror whose reflectance is Schlick's Fresnel with F0 = `reflectance`."""

    def __init__(self, props):
        mi.BSDF.__init__(self, props)
        self.f0 = _color(props, "reflectance", 1.0)
        self.two_sided = props.get("two_sided", True)
        self.m_flags = mi.BSDFFlags.DeltaReflection | _sides(self.two_sided)
        self.m_components = [self.m_flags]

    def sample(self, ctx, si, sample1, sample2, active=True):
        wi, _ = _two_sided_frame(si.wi, si.wi, self.two_sided)
        cos_i = mi.Frame3f.cos_theta(wi)
        bs = dr.zeros(mi.BSDFSample3f)
        active = mi.Bool(active) & (cos_i > 0.0) & ctx.is_enabled(mi.BSDFFlags.DeltaReflection)
        bs.wo = _unflip(si.wi, mi.reflect(wi), self.two_sided)
        bs.pdf = dr.select(active, 1.0, 0.0)
        bs.eta = 1.0
        bs.sampled_type = mi.UInt32(+mi.BSDFFlags.DeltaReflection)
        bs.sampled_component = mi.UInt32(0)
        return bs, dr.select(active, _schlick(self.f0, cos_i), 0.0)

    def eval(self, ctx, si, wo, active=True):
        return mi.Color3f(0.0)

    def pdf(self, ctx, si, wo, active=True):
        return mi.Float(0.0)

    def eval_pdf(self, ctx, si, wo, active=True):
        return mi.Color3f(0.0), mi.Float(0.0)

    def traverse(self, callback):
        pass

    def to_string(self):
        return "LancerSchlickMirror[f0=%s]" % self.f0


class GgxConductor(mi.BSDF):
    """Rough mirror: F(wi.h) D(h) G2(wi, wo) / (4 cos_i), F = Schlick with coloured F0."""

    def __init__(self, props):
        mi.BSDF.__init__(self, props)
        self.f0 = _color(props, "reflectance", 1.0)
        self.alpha = float(props.get("alpha", 0.1))
        self.two_sided = props.get("two_sided", True)
        self.m_flags = mi.BSDFFlags.GlossyReflection | _sides(self.two_sided)
        self.m_components = [self.m_flags]

    def _distr(self):
        return mi.MicrofacetDistribution(mi.MicrofacetType.GGX, self.alpha, True)

    def sample(self, ctx, si, sample1, sample2, active=True):
        distr = self._distr()
        wi, _ = _two_sided_frame(si.wi, si.wi, self.two_sided)
        active = mi.Bool(active) & (mi.Frame3f.cos_theta(wi) > 0.0) & ctx.is_enabled(mi.BSDFFlags.GlossyReflection)
        m, pdf_m = distr.sample(wi, sample2)
        wo = mi.reflect(wi, m)
        active &= (mi.Frame3f.cos_theta(wo) > 0.0) & (pdf_m > 0.0)
        bs = dr.zeros(mi.BSDFSample3f)
        bs.wo = _unflip(si.wi, wo, self.two_sided)
        bs.pdf = dr.select(active, pdf_m / (4.0 * dr.abs(dr.dot(wo, m))), 0.0)
        bs.eta = 1.0
        bs.sampled_type = mi.UInt32(+mi.BSDFFlags.GlossyReflection)
        bs.sampled_component = mi.UInt32(0)
        # f cos / pdf = F G2 / G1(wi) for visible-normal sampling
        weight = _schlick(self.f0, dr.dot(wi, m)) * (_g2(distr, wi, wo) / _g1(distr, wi))
        return bs, dr.select(active, weight, 0.0)

    def eval(self, ctx, si, wo, active=True):
        return self.eval_pdf(ctx, si, wo, active)[0]

    def pdf(self, ctx, si, wo, active=True):
        return self.eval_pdf(ctx, si, wo, active)[1]

    def eval_pdf(self, ctx, si, wo, active=True):
        distr = self._distr()
        wi, wo = _two_sided_frame(si.wi, wo, self.two_sided)
        cos_i, cos_o = mi.Frame3f.cos_theta(wi), mi.Frame3f.cos_theta(wo)
        active = mi.Bool(active) & (cos_i > 0.0) & (cos_o > 0.0) & ctx.is_enabled(mi.BSDFFlags.GlossyReflection)
        m = dr.normalize(wi + wo)
        d = distr.eval(m)
        f = _schlick(self.f0, dr.dot(wi, m)) * (d * _g2(distr, wi, wo) / (4.0 * cos_i))
        pdf = _g1(distr, wi) * d / (4.0 * cos_i)
        return dr.select(active, f, 0.0), dr.select(active, pdf, 0.0)

    def traverse(self, callback):
        pass

    def to_string(self):
        return "LancerGgxConductor[f0=%s, alpha=%g]" % (self.f0, self.alpha)


class GgxDielectric(mi.BSDF):
    """Rough glass: reflection or refraction through a GGX visible normal, chosen with the
    probability of its exact Fresnel term; int_ior inside (the side opposite the normal)."""

    def __init__(self, props):
        mi.BSDF.__init__(self, props)
        self.eta = float(props.get("int_ior", 1.5)) / float(props.get("ext_ior", 1.0))
        self.alpha = float(props.get("alpha", 0.1))
        self.m_flags = (mi.BSDFFlags.GlossyReflection | mi.BSDFFlags.GlossyTransmission
                        | mi.BSDFFlags.FrontSide | mi.BSDFFlags.BackSide | mi.BSDFFlags.NonSymmetric)
        self.m_components = [mi.BSDFFlags.GlossyReflection | mi.BSDFFlags.FrontSide | mi.BSDFFlags.BackSide,
                             mi.BSDFFlags.GlossyTransmission | mi.BSDFFlags.FrontSide | mi.BSDFFlags.BackSide
                             | mi.BSDFFlags.NonSymmetric]

    def _distr(self):
        return mi.MicrofacetDistribution(mi.MicrofacetType.GGX, self.alpha, True)

    def _side(self, wi):
        """(wi flipped to the upper side, sign, eta_t / eta_i on wi's side)."""
        outside = mi.Frame3f.cos_theta(wi) > 0.0
        s = dr.select(outside, 1.0, -1.0)
        eta = dr.select(outside, self.eta, 1.0 / self.eta)
        return mi.Vector3f(wi.x, wi.y, wi.z * s), s, eta

    def sample(self, ctx, si, sample1, sample2, active=True):
        distr = self._distr()
        wi, s, eta = self._side(si.wi)
        active = mi.Bool(active) & (mi.Frame3f.cos_theta(wi) > 0.0)
        m, pdf_m = distr.sample(wi, sample2)
        c = dr.dot(wi, m)
        f, cos_t, eta_it, eta_ti = mi.fresnel(c, eta)
        reflect = sample1 < f
        wr = mi.reflect(wi, m)
        wt = mi.refract(wi, m, cos_t, eta_ti)
        wo = dr.select(reflect, wr, wt)
        ok = active & (pdf_m > 0.0) & dr.select(reflect, mi.Frame3f.cos_theta(wr) > 0.0,
                                                 mi.Frame3f.cos_theta(wt) < 0.0)
        ok &= dr.select(reflect, ctx.is_enabled(mi.BSDFFlags.GlossyReflection, 0),
                        ctx.is_enabled(mi.BSDFFlags.GlossyTransmission, 1))
        g = _g2(distr, wi, wo) / _g1(distr, wi)
        # radiance crossing the interface is scaled by 1/eta^2 (Mitsuba's convention)
        weight = dr.select(reflect, g, g * dr.select(ctx.mode == mi.TransportMode.Radiance, dr.square(eta_ti), 1.0))
        jac_t = dr.abs(dr.dot(wt, m)) * dr.square(eta) / dr.square(c + eta * dr.dot(wt, m))
        pdf = dr.select(reflect, f * pdf_m / (4.0 * dr.abs(dr.dot(wr, m))), (1.0 - f) * pdf_m * jac_t)
        bs = dr.zeros(mi.BSDFSample3f)
        bs.wo = mi.Vector3f(wo.x, wo.y, wo.z * s)
        bs.pdf = dr.select(ok, pdf, 0.0)
        bs.eta = dr.select(reflect, 1.0, eta_it)
        bs.sampled_type = dr.select(reflect, mi.UInt32(+mi.BSDFFlags.GlossyReflection),
                                    mi.UInt32(+mi.BSDFFlags.GlossyTransmission))
        bs.sampled_component = dr.select(reflect, mi.UInt32(0), mi.UInt32(1))
        return bs, dr.select(ok, mi.Color3f(weight), 0.0)

    def eval(self, ctx, si, wo, active=True):
        return self.eval_pdf(ctx, si, wo, active)[0]

    def pdf(self, ctx, si, wo, active=True):
        return self.eval_pdf(ctx, si, wo, active)[1]

    def eval_pdf(self, ctx, si, wo, active=True):
        distr = self._distr()
        wi, s, eta = self._side(si.wi)
        wo = mi.Vector3f(wo.x, wo.y, wo.z * s)
        cos_i, cos_o = mi.Frame3f.cos_theta(wi), mi.Frame3f.cos_theta(wo)
        reflect = cos_o > 0.0
        active = mi.Bool(active) & (cos_i > 0.0) & (cos_o != 0.0)
        active &= dr.select(reflect, ctx.is_enabled(mi.BSDFFlags.GlossyReflection, 0),
                            ctx.is_enabled(mi.BSDFFlags.GlossyTransmission, 1))
        # the half vector on wi's side, for either lobe
        m = dr.normalize(dr.select(reflect, wi + wo, wi + eta * wo))
        m = dr.select(m.z < 0.0, -m, m)
        c, co = dr.dot(wi, m), dr.dot(wo, m)
        active &= (c > 0.0) & dr.select(reflect, co > 0.0, co < 0.0)
        f, _, _, eta_ti = mi.fresnel(c, eta)
        d = distr.eval(m)
        g2 = _g2(distr, wi, wo)
        vis = _g1(distr, wi) * c * d / cos_i  # visible-normal density of m
        denom = dr.square(c + eta * co)
        radiance = dr.select(ctx.mode == mi.TransportMode.Radiance, dr.square(eta_ti), 1.0)
        f_r = f * d * g2 / (4.0 * cos_i)
        f_t = (1.0 - f) * d * g2 * c * dr.abs(co) * dr.square(eta) / (cos_i * denom) * radiance
        pdf_r = f * vis / (4.0 * c)
        pdf_t = (1.0 - f) * vis * dr.abs(co) * dr.square(eta) / denom
        value = dr.select(reflect, f_r, f_t)
        pdf = dr.select(reflect, pdf_r, pdf_t)
        return dr.select(active, mi.Color3f(value), 0.0), dr.select(active, pdf, 0.0)

    def traverse(self, callback):
        pass

    def to_string(self):
        return "LancerGgxDielectric[eta=%g, alpha=%g]" % (self.eta, self.alpha)


class BlinnPhong(mi.BSDF):
    """albedo / pi + specular (e + 8) / (8 pi) (n.h)^e, cosine-weighted; a diffuse lobe to Mitsuba."""

    def __init__(self, props):
        mi.BSDF.__init__(self, props)
        self.albedo = props.get_texture("reflectance")  # a colour or a Mitsuba texture
        self.specular = _color(props, "specular", 0.0)
        self.exponent = float(props.get("exponent", 0.0))
        self.two_sided = props.get("two_sided", True)
        self.m_flags = mi.BSDFFlags.DiffuseReflection | _sides(self.two_sided)
        self.m_components = [self.m_flags]

    def sample(self, ctx, si, sample1, sample2, active=True):
        wi, _ = _two_sided_frame(si.wi, si.wi, self.two_sided)
        active = mi.Bool(active) & (mi.Frame3f.cos_theta(wi) > 0.0) & ctx.is_enabled(mi.BSDFFlags.DiffuseReflection)
        wo = mi.warp.square_to_cosine_hemisphere(sample2)
        pdf = mi.warp.square_to_cosine_hemisphere_pdf(wo)
        bs = dr.zeros(mi.BSDFSample3f)
        bs.wo = _unflip(si.wi, wo, self.two_sided)
        bs.pdf = dr.select(active, pdf, 0.0)
        bs.eta = 1.0
        bs.sampled_type = mi.UInt32(+mi.BSDFFlags.DiffuseReflection)
        bs.sampled_component = mi.UInt32(0)
        value = self._f(si, wi, wo) * mi.Frame3f.cos_theta(wo)
        return bs, dr.select(active & (pdf > 0.0), value / pdf, 0.0)

    def _f(self, si, wi, wo):
        h = dr.normalize(wi + wo)
        lobe = (self.exponent + 8.0) / (8.0 * dr.pi) * dr.power(dr.maximum(0.0, h.z), self.exponent)
        return self.albedo.eval(si) * dr.inv_pi + self.specular * lobe

    def eval(self, ctx, si, wo, active=True):
        return self.eval_pdf(ctx, si, wo, active)[0]

    def pdf(self, ctx, si, wo, active=True):
        return self.eval_pdf(ctx, si, wo, active)[1]

    def eval_pdf(self, ctx, si, wo, active=True):
        wi, wo = _two_sided_frame(si.wi, wo, self.two_sided)
        cos_o = mi.Frame3f.cos_theta(wo)
        active = mi.Bool(active) & (mi.Frame3f.cos_theta(wi) > 0.0) & (cos_o > 0.0)
        active &= ctx.is_enabled(mi.BSDFFlags.DiffuseReflection)
        value = self._f(si, wi, wo) * cos_o
        return dr.select(active, value, 0.0), dr.select(active, mi.warp.square_to_cosine_hemisphere_pdf(wo), 0.0)

    def traverse(self, callback):
        pass

    def to_string(self):
        return "LancerBlinnPhong[exponent=%g]" % self.exponent


_registered = False


def register():
    global _registered
    if _registered:
        return
    mi.register_bsdf("lancer_schlick_mirror", lambda p: SchlickMirror(p))
    mi.register_bsdf("lancer_ggx_conductor", lambda p: GgxConductor(p))
    mi.register_bsdf("lancer_ggx_dielectric", lambda p: GgxDielectric(p))
    mi.register_bsdf("lancer_blinn_phong", lambda p: BlinnPhong(p))
    _registered = True
