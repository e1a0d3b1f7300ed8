"""What the composite BSDFs share: reading their nested plugins, nested two-sided BSDFs,
and the perturbed shading frame of normal and bump maps.

A composite (``mask``, ``blendbsdf``, ``normalmap``, ``bumpmap``) declares its nested
BSDFs as ``param.plugin()``, so that the per-lane dispatch runs each lane's own nested
BSDF (:class:`gptrace.plugin.LanePlugin`). Whether it has a non-delta lobe follows from
its children: ``smooth`` is an instance attribute, part of :meth:`static_key`.
"""
from __future__ import annotations

from dataclasses import replace

from gptrace import param, registry
from gptrace.backend import Array3f, Bool, Float, dr
from gptrace.core.frame import Frame

from .bsdf import BSDF


def read_nested(props, bsdfs: int, textures: int = 0, skip=()):
    """(BSDFs, textures): the plugins nested in ``props`` under any name but those in
    ``skip`` (parameters read by name), built in the order given, which is the order
    Mitsuba 3.9.1 gives them too. Exactly ``bsdfs`` BSDFs and ``textures`` textures
    must be there, as Mitsuba requires."""
    found = {"bsdf": [], "texture": []}
    for key, child in props.children():
        if key in skip:
            continue
        kind = registry.kind_of(child.get("type"))
        if kind not in found:  # unknown types too: the BSDF builder's error lists ours
            kind = "bsdf"
        found[kind].append((key, child))
    for kind, want in (("bsdf", bsdfs), ("texture", textures)):
        if len(found[kind]) != want:
            raise props.error(f"needs exactly {want} nested {kind} plugin(s) "
                              f"(got {len(found[kind])})")
    built = [props.ctx.build(child, "bsdf", key) for key, child in found["bsdf"]]
    return built, [props.ctx.build(child, "texture", key) for key, child in found["texture"]]


def fraction(texture, si, active) -> Float:
    """A float texture's value (its channel average) clamped to [0, 1]: Mitsuba reads a
    mask's opacity and a blend's weight so, accepting any value when loading."""
    return dr.clip(texture.eval_1(si, active), 0.0, 1.0)


class Composite(BSDF):
    """A BSDF of nested BSDFs: ``smooth`` (whether it has a non-delta lobe) follows from
    them, per instance, and selects the kernel."""

    def static_key(self):
        return (self.smooth,)


def _tan_theta_2(v: Array3f) -> Float:
    return dr.maximum(dr.fma(-v.z, v.z, 1.0), 0.0) / (v.z * v.z)


def shadow_terminator(n: Array3f, wo: Array3f) -> Float:
    """The shadowing factor of a perturbed normal ``n`` for ``wo`` (both in the
    unperturbed shading frame): Estevez et al., "A Microfacet-Based Shadowing Function to
    Solve the Bump Terminator Problem" (Ray Tracing Gems, 2019), as Mitsuba's
    ``eval_shadow_terminator``: ``2 / (1 + sqrt(1 + α² tan² θo))`` with
    ``α² = min(tan² θn / 8, 1)``."""
    alpha2 = dr.minimum(0.125 * _tan_theta_2(n), 1.0)
    return 2.0 / (1.0 + dr.sqrt(1.0 + alpha2 * _tan_theta_2(wo)))


class PerturbedBSDF(Composite):
    """A nested BSDF evaluated in a perturbed shading frame (Mitsuba 3.9.1's normal and
    bump maps). A subclass gives the perturbed normal, unnormalised and in the
    unperturbed shading frame (:meth:`perturbation`). Then, as in Mitsuba:

    - with ``flip_invalid_normals`` (default true) a normal whose side of the tangent
      plane of ``n`` differs from ``wi``'s is mirrored to ``(-x, -y, z)`` (Schüssler et
      al., "Microfacet-based Normal Mapping for Robust Monte Carlo Path Tracing", 2017);
    - the frame is the normalised normal ``n``, a tangent ``s`` orthogonal to it
      (:meth:`tangent`; by default ``normalize(x - n n.x)``, the shading tangent made
      orthogonal to ``n``) and ``t = n × s``; a degenerate normal (zero, or along the
      tangent) makes the frame NaN and the BSDF 0 there, as in Mitsuba 3.9.1;
    - a direction is evaluated only where it lies on the same side of the surface in
      both frames (``wo.z`` and its perturbed z agree in sign);
    - with ``use_shadowing_function`` (default true) values and sample weights are
      multiplied by :func:`shadow_terminator`.
    """

    nested = param.plugin()

    def read_common(self, props, bsdf: BSDF):
        self.nested = bsdf
        self.smooth = bsdf.smooth
        self.flip_invalid_normals = props.bool("flip_invalid_normals", True)
        self.use_shadowing_function = props.bool("use_shadowing_function", True)

    def static_key(self):
        return super().static_key() + (self.flip_invalid_normals, self.use_shadowing_function)

    def perturbation(self, si, active) -> Array3f:
        raise NotImplementedError

    def tangent(self, si, n: Array3f) -> Array3f:
        """The perturbed frame's ``s`` for its normal ``n`` (in the shading frame)."""
        return dr.normalize(Array3f(1.0, 0.0, 0.0) - n * n.x)

    def frames(self, si, active):
        """(the perturbed frame in the shading frame, the interaction the nested BSDF
        sees: that frame in world space, and ``wi`` in it)."""
        n = self.perturbation(si, active)
        if self.flip_invalid_normals:
            flip = si.wi.z * dr.dot(si.wi, n) <= 0
            n = dr.select(flip, Array3f(-n.x, -n.y, n.z), n)
        n = dr.normalize(n)
        s = self.tangent(si, n)
        local = Frame(s, dr.cross(n, s), n)
        world = Frame(si.sh_frame.to_world(local.s), si.sh_frame.to_world(local.t),
                      si.sh_frame.to_world(local.n))
        return local, replace(si, sh_frame=world, wi=local.to_local(si.wi))

    def eval_pdf(self, si, wo, active=True):
        local, si_p = self.frames(si, active)
        wo_p = local.to_local(wo)
        ok = Bool(active) & (wo.z * wo_p.z > 0)
        value, pdf = self.nested.eval_pdf(si_p, wo_p, ok)
        if self.use_shadowing_function:
            value = value * shadow_terminator(local.n, wo)
        return dr.select(ok, value, 0.0), dr.select(ok, pdf, 0.0)

    def sample(self, si, u1, u2, active=True):
        local, si_p = self.frames(si, active)
        bs, weight = self.nested.sample(si_p, u1, u2, active)
        wo = local.to_world(bs.wo)
        ok = Bool(active) & dr.any(weight != 0) & (bs.wo.z * wo.z > 0)
        bs.wo = wo
        bs.pdf = dr.select(ok, bs.pdf, 0.0)
        if self.use_shadowing_function:
            weight = weight * shadow_terminator(local.n, wo)
        return bs, dr.select(ok, weight, 0.0)
