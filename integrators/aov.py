r"""``aov``: arbitrary output variables, the geometry a camera ray first hits.

Mitsuba's ``aov`` integrator (``src/integrators/aov.cpp``). ``aovs`` lists
``<name>:<type>`` pairs, separated by commas; each type gives channels named after it:

- ``depth``: ray distance t of the hit, 0 for a miss (``name.T``; as ``depth``);
- ``position``: the hit point p (``name.X/Y/Z``);
- ``uv``: surface coordinates (``name.U/V``);
- ``geo_normal``, ``sh_normal``: geometric and shading normals (``name.X/Y/Z``);
- ``dp_du``, ``dp_dv``: the position's partial derivatives (``name.X/Y/Z``);
- ``prim_index``: the triangle's index within its mesh, 0 on analytic shapes
  (``name.I``). gptrace's ``rectangle`` is two triangles, the second where v > u;
  Mitsuba 3.9.1's rectangle is analytic and reports 1 where u + v > 1 instead;
- ``shape_index``: 1 + the shape's index in the scene, 0 for a miss (``name.I``).
  Mitsuba writes an instance id of its own object registry there, which numbers the
  same shapes differently from one process to the next; only the partition into shapes
  is comparable.

Every value is 0 where the ray hits nothing. A nested integrator (any key) is rendered
alongside, into ``key.R/G/B/A`` (A: 1 where it is valid), before the AOVs as in Mitsuba
3.9.1; the first one's result is also the integrator's own (L, valid), and without one
that is (0, false). Mitsuba's ``albedo``, ``duv_dx`` and ``duv_dy`` types are not
supported (gptrace's BSDFs have no diffuse-reflectance query, and its rays no
differentials).

:meth:`AOVIntegrator.sample_aovs` returns the channels, named by :meth:`aov_names`;
:meth:`sample` gives the render loop the image (the nested integrator's spectrum); the
layers hold its linear sRGB (:func:`integrators.common.layer_rgb`).
"""
from __future__ import annotations

from gptrace.backend import Bool, Float, UInt32, dr
from gptrace.core import variant
from gptrace.registry import register

from .common import Integrator, layer_rgb, sample_with_aovs

#: Type -> channel suffixes, in Mitsuba's order.
AOV_TYPES = {"depth": "T", "position": "XYZ", "uv": "UV", "geo_normal": "XYZ",
             "sh_normal": "XYZ", "dp_du": "XYZ", "dp_dv": "XYZ", "prim_index": "I",
             "shape_index": "I"}
#: Mitsuba types gptrace does not compute, and why.
UNSUPPORTED = {"albedo": "gptrace's BSDFs have no diffuse-reflectance query",
               "duv_dx": "gptrace traces no ray differentials",
               "duv_dy": "gptrace traces no ray differentials"}


@register("integrator", "aov")
class AOVIntegrator(Integrator):
    variants = ("rgb", "spectral", "mono")

    def __init__(self, props):
        if not props.has("aovs"):
            raise props.error("missing required parameter 'aovs'")
        self.aovs = []                 # (name, type)
        for token in props.string("aovs").split(","):
            token = token.strip()
            if not token:
                continue
            item = [s.strip() for s in token.split(":")]
            if len(item) != 2 or not item[0] or not item[1]:
                raise props.error(f"invalid AOV specification '{token}': require a "
                                  "<name>:<type> pair")
            name, kind = item
            if kind in UNSUPPORTED:
                raise props.error(f"AOV type '{kind}' is not supported "
                                  f"({UNSUPPORTED[kind]})")
            if kind not in AOV_TYPES:
                raise props.error(f"invalid AOV type '{kind}' (one of "
                                  f"{', '.join(AOV_TYPES)})")
            self.aovs.append((name, kind))
        self.integrators = [(key, props.ctx.build(child, "integrator", key))
                            for key, child in props.children()]
        if not self.aovs and not self.integrators:
            raise props.error("no AOVs and no nested integrator: nothing to render")

    def aov_names(self) -> list[str]:
        """The channel names of :meth:`sample_aovs`, Mitsuba's, in its order: the nested
        integrators' first, then the AOVs in the order ``aovs`` lists them."""
        names = []
        for key, integrator in self.integrators:
            names += [f"{key}.{c}" for c in getattr(integrator, "aov_names", list)()]
            names += [f"{key}.{c}" for c in "RGBA"]
        return names + [f"{name}.{c}" for name, kind in self.aovs for c in AOV_TYPES[kind]]

    def sample(self, scene, sampler, ray, active=True):
        """The first nested integrator's (L, valid), or (0, false) without one."""
        L, valid, _ = self.sample_aovs(scene, sampler, ray, active)
        return L, valid

    def sample_aovs(self, scene, sampler, ray, active=True):
        """(L, valid, channels): the channels as Floats, in :meth:`aov_names` order."""
        n = dr.width(ray.o)
        channels = []
        L, valid = dr.zeros(variant.spectrum_type(), n), dr.zeros(Bool, n)
        for k, (_, integrator) in enumerate(self.integrators):
            L_k, valid_k, nested = sample_with_aovs(integrator, scene, sampler, ray, active)
            rgb = layer_rgb(L_k, ray.wavelengths)
            channels += nested + [rgb.x, rgb.y, rgb.z, dr.select(valid_k, 1.0, 0.0)]
            if k == 0:
                L, valid = L_k, valid_k
        si = scene.ray_intersect(ray, active)
        for _, kind in self.aovs:
            channels += [dr.select(si.valid, v, 0.0) for v in self._values(scene, si, kind)]
        return L, valid, channels

    @staticmethod
    def _values(scene, si, kind: str) -> list:
        """The channels of AOV type ``kind`` at ``si`` (before misses are zeroed)."""
        if kind == "depth":
            return [si.t]
        if kind == "uv":
            return [si.uv.x, si.uv.y]
        if kind == "prim_index":
            meshes = scene.shapes.meshes
            if scene.shapes.n_triangles == 0:
                return [dr.zeros(Float, dr.width(si.t))]
            # si.prim indexes the scene's merged triangle buffer; Mitsuba counts
            # triangles within each mesh.
            on_mesh = si.valid & (dr.gather(UInt32, scene.shapes.is_mesh, si.shape,
                                            si.valid) != 0)
            first = dr.gather(UInt32, meshes.tri_offset, si.shape, on_mesh)
            return [Float(dr.select(on_mesh, si.prim - first, 0))]
        if kind == "shape_index":
            return [Float(si.shape + 1)]
        v = {"position": si.p, "geo_normal": si.n, "sh_normal": si.sh_frame.n,
             "dp_du": si.dp_du, "dp_dv": si.dp_dv}[kind]
        return [v.x, v.y, v.z]
