"""A Mitsuba 3 integrator (`lancer_whitted`) with the expected value of lancer's Whitted integrator.

lancer (src/render/whitted_integrator.cpp) at every hit of a ray of depth d (camera ray: 0):
  * adds the emission of the surface (area lights; front side unless two-sided);
  * surfaces with a non-delta reflection lobe (diffuse, Blinn-Phong, rough mirror) get direct
    light: every light, `light_samples` shadow rays per area light; glass blocks shadow rays;
    on rough mirrors light samples and lobe samples are combined by the power heuristic;
  * if d < max_depth, rays continue along delta lobes (mirror, glass: both the reflected and the
    refracted ray, weighted by Fresnel) and glossy lobes (GGX visible normals; rough mirrors'
    lobe rays see area lights with the MIS weight, rough glass is never light-sampled, so what
    its lobe rays hit counts in full); diffuse surfaces do not continue (no indirect diffuse);
  * rays that leave the scene see the background colour, which lights nothing;
  * radiance inside an absorbing dielectric is attenuated by exp(-sigma_a * distance).
This integrator makes the same choices with different estimators of the same integrals: one
lobe is sampled per hit (glass chooses reflection or refraction with probability F, which has the
split's mean), one lobe ray per glossy hit instead of lancer's `glossy_samples`, one shadow ray
per delta light, `light_samples` per area light (chosen by Mitsuba's own sample_direction:
area sampling for meshes and disks, the cone for spheres).

Properties: max_depth (8), light_samples (1), background_r/g/b (0), mis (True).
"""
import drjit as dr
import mitsuba as mi


def _has_any(flags, mask):
    """Whether a per-lane flag word has any of the bits of mask (an int of OR-ed flags)."""
    return (flags & mi.UInt32(int(mask))) != 0


_SCATTER = int(mi.BSDFFlags.Delta) | int(mi.BSDFFlags.Glossy) | int(mi.BSDFFlags.Null)


def _power(a, b):
    a2, b2 = dr.square(a), dr.square(b)
    return dr.select(a2 + b2 > 0.0, a2 / (a2 + b2), 0.0)


class LancerWhitted(mi.SamplingIntegrator):
    def __init__(self, props):
        mi.SamplingIntegrator.__init__(self, props)
        self.max_depth = int(props.get("max_depth", 8))
        self.light_samples = int(props.get("light_samples", 1))
        self.mis = bool(props.get("mis", True))
        # lancer does not trace rays whose path weight (the product of its split weights: Fresnel R
        # or (1 - R) / eta^2 at glass, the mirror's reflectance, lobe weights / glossy_samples,
        # absorption) is below min_weight (max over channels)
        self.min_weight = float(props.get("min_weight", 1e-4))
        self.glossy_samples = int(props.get("glossy_samples", 4))
        self.background = mi.Color3f(float(props.get("background_r", 0.0)), float(props.get("background_g", 0.0)),
                                     float(props.get("background_b", 0.0)))

    def _direct(self, scene, sampler, si, bsdf, lit, mis):
        """Direct light at si from every emitter (not the environment's escape term)."""
        ctx = mi.BSDFContext()
        total = mi.Color3f(0.0)
        for em in scene.emitters():
            delta = mi.has_flag(em.flags(), mi.EmitterFlags.Delta)
            n = 1 if delta else self.light_samples
            for _ in range(n):
                ds, em_weight = em.sample_direction(si, sampler.next_2d(lit), lit)
                ok = lit & (ds.pdf > 0.0) & (dr.max(em_weight) > 0.0)
                ok &= ~scene.ray_test(si.spawn_ray_to(ds.p), ok)
                f, pdf_lobe = bsdf.eval_pdf(ctx, si, si.to_local(ds.d), ok)
                w = 1.0 if delta else dr.select(mis, _power(n * ds.pdf, pdf_lobe), 1.0)
                total += dr.select(ok, f * em_weight * (w / n), 0.0)
        return total

    @dr.syntax
    def sample(self, scene, sampler, ray, medium=None, active=True):
        ray = mi.Ray3f(ray)
        active = mi.Bool(active)
        L = mi.Color3f(0.0)
        beta = mi.Color3f(1.0)
        depth = mi.UInt32(0)
        valid = mi.Bool(False)
        lobe_pdf = mi.Float(0.0)  # MIS density of the lobe that chose ray (0: emission counts in full)
        split_weight = mi.Color3f(1.0)  # the weight lancer's ray would carry (for min_weight)
        split = mi.Bool(False)  # a glossy hit upstream already split the path (lancer: 1 lobe ray after it)
        prev_it = dr.zeros(mi.SurfaceInteraction3f)
        cur_medium = dr.zeros(mi.MediumPtr)
        ctx = mi.BSDFContext(mi.TransportMode.Radiance, _SCATTER)
        env = scene.environment()
        n_light = float(self.light_samples)

        while active:
            si = scene.ray_intersect(ray, active)
            valid |= active & si.is_valid() & (depth == 0)

            # Beer-Lambert over the segment inside an absorbing medium
            # (calls through a null pointer return zeros: no medium, no emitter)
            mei = dr.zeros(mi.MediumInteraction3f)
            mei.p = ray.o
            _, _, sigma_t = cur_medium.get_scattering_coefficients(mei, active)
            absorbs = active & (dr.max(sigma_t) > 0.0)
            if absorbs:
                # a ray that leaves the scene inside a medium (an open surface) travels an infinite
                # distance: nothing is left where sigma > 0, everything where sigma = 0 (not 0 * inf)
                tr = dr.select(sigma_t > 0.0, dr.exp(-sigma_t * si.t), 1.0)
                beta *= tr
                split_weight *= tr

            # escaping rays: the background (and an environment light, when there is one)
            miss = active & ~si.is_valid()
            if miss:
                L += beta * self.background
            if env is not None:
                ds_env = mi.DirectionSample3f(scene, si, prev_it)
                w_env = dr.select(lobe_pdf > 0.0,
                                  _power(lobe_pdf, n_light * env.pdf_direction(prev_it, ds_env, miss & (lobe_pdf > 0.0))),
                                  1.0)
                L += dr.select(miss, beta * w_env * env.eval(si, miss), 0.0)

            # emission of the surface hit, MIS-weighted against light sampling after a glossy lobe
            active &= si.is_valid()
            em = si.emitter(scene, active)
            hit_em = active
            ds_em = mi.DirectionSample3f(scene, si, prev_it)
            pdf_em = em.pdf_direction(prev_it, ds_em, hit_em & (lobe_pdf > 0.0))
            w_em = dr.select(lobe_pdf > 0.0, _power(lobe_pdf, n_light * pdf_em), 1.0)
            L += dr.select(hit_em, beta * w_em * em.eval(si, hit_em), 0.0)

            # direct light on surfaces with a non-delta reflection lobe (not on glass)
            bsdf = si.bsdf(ray)
            flags = bsdf.flags()
            can_bounce = depth < self.max_depth
            lit = active & mi.has_flag(flags, mi.BSDFFlags.Smooth) & ~mi.has_flag(flags, mi.BSDFFlags.Transmission)
            mis_here = lit & can_bounce & mi.has_flag(flags, mi.BSDFFlags.Glossy) & self.mis
            L += beta * self._direct(scene, sampler, si, bsdf, lit, mis_here)

            # continue along a delta or glossy lobe
            go = active & can_bounce & _has_any(flags, _SCATTER)
            bs, weight = bsdf.sample(ctx, si, sampler.next_1d(go), sampler.next_2d(go), go)
            go &= _has_any(bs.sampled_type, _SCATTER)
            go &= dr.max(weight) > 0.0
            passes = mi.has_flag(bs.sampled_type, mi.BSDFFlags.Null)  # an interface that changes no medium
            # radiance refracted into a medium of relative index eta carries 1/eta^2 (Mitsuba's
            # dielectrics and lancer alike, issue 14, item I)
            beta *= dr.select(go, weight, 0.0)
            # lancer's weight for this ray: the chosen branch's share of the split (delta lobes:
            # weight * pdf = R or (1 - R) / eta^2), or the lobe weight / glossy_samples
            glossy = mi.has_flag(bs.sampled_type, mi.BSDFFlags.Glossy)
            k = dr.select(glossy & ~split, float(self.glossy_samples), 1.0)
            share = dr.select(glossy, weight / k, weight * bs.pdf)
            split_weight *= dr.select(go, share, 0.0)
            split |= go & glossy
            go &= dr.max(split_weight) >= self.min_weight
            mis_lobe = (mi.has_flag(bs.sampled_type, mi.BSDFFlags.GlossyReflection)
                        & ~mi.has_flag(flags, mi.BSDFFlags.Transmission) & self.mis)
            lobe_pdf = dr.select(passes, lobe_pdf, dr.select(mis_lobe, bs.pdf, 0.0))
            if ~passes:
                prev_it = mi.SurfaceInteraction3f(si)
            ray = si.spawn_ray(si.to_world(bs.wo))
            if si.is_medium_transition():
                cur_medium = si.target_medium(ray.d)
            depth += dr.select(passes, mi.UInt32(0), mi.UInt32(1))
            active = go

        return L, valid, []

    def aov_names(self):
        return []

    def to_string(self):
        return "LancerWhitted[max_depth=%d, light_samples=%d]" % (self.max_depth, self.light_samples)


_registered = False


def register():
    global _registered
    if not _registered:
        mi.register_integrator("lancer_whitted", lambda props: LancerWhitted(props))
        _registered = True
