"""The shape interface.

A shape owns its intersection, its surface interaction (point, normals, uv, ∂p/∂u,
∂p/∂v) and its sampling. Triangle meshes (:class:`~gptrace.shapes.mesh.Mesh`) are merged
into one accelerated set; every other shape is *analytic*: its kernels read only the
parameters it declares (:mod:`gptrace.param`) and its static attributes; the parameters
are literals for a lone instance and values gathered per lane where several share one
kernel (:mod:`gptrace.shapes.analytic_set`).

``flip_normals`` is applied by the shape itself, to the geometric and shading normals of
its interactions and to the normals of its position samples.
"""
from __future__ import annotations

import numpy as np

from gptrace import param, registry
from gptrace.backend import Array2f, Array3f, Float, dr
from gptrace.plugin import Plugin, f32, vector


def area_to_solid_angle(pdf_area: Float, ref_p: Array3f, p: Array3f, n: Array3f) -> Float:
    """Density per solid angle at ``ref_p`` of a point density per area at ``p`` (normal
    ``n``): ``pdf_Ω = pdf_A d² / |cos θ|`` (pbrt-v4 eq. 4.9); 0 where it is not finite."""
    d = p - ref_p
    dist2 = dr.squared_norm(d)
    pdf = pdf_area * dist2 / dr.abs(dr.dot(d, n) * dr.rsqrt(dist2))
    return dr.select(dr.isfinite(pdf), pdf, 0.0)


def scalar(x):
    """A float parameter as a kernel value: a gathered ``Float`` as it is, a host value
    rounded to float32 (a literal)."""
    return x if isinstance(x, Float) else f32(x)


def linear(columns, v: Array3f) -> Array3f:
    """``M v`` for the 3x3 matrix ``M`` with the given columns (host or gathered)."""
    a, b, c = (vector(x) for x in columns)
    return a * v.x + b * v.y + c * v.z


def linear_transposed(columns, v: Array3f) -> Array3f:
    """``Mᵀ v`` for the 3x3 matrix ``M`` with the given columns (host or gathered)."""
    a, b, c = (vector(x) for x in columns)
    return Array3f(*[x.x * v.x + x.y * v.y + x.z * v.z for x in (a, b, c)])


def affine(columns, v: Array3f) -> Array3f:
    """``M v + t`` for ``columns`` = (the three columns of M, t)."""
    return linear(columns[:3], v) + vector(columns[3])


class Shape(Plugin):
    """A shape plugin: common properties, and the kernels analytic shapes implement."""

    kind = "shape"
    is_mesh = False
    bsdf = param.host()      # its BSDF dict entry, built by the loader
    emitter = param.host()   # its emitter dict entry, built by the loader
    media = param.host()     # "interior"/"exterior" -> medium dict entry, built by the loader
    sensor = param.host()    # its sensor dict entry (an irradiance meter), built by the loader
    #: Names of nested plugins that are the subclass's own parameters (``ellipsoidsmesh``'s
    #: ``shell`` mesh), left to it.
    NESTED_PARAMETERS: tuple[str, ...] = ()

    def __init__(self, props):
        super().__init__(props)
        self.flip_normals = props.bool("flip_normals", False)
        self.bsdf = None
        self.emitter = self.sensor = None
        self.media = {}
        for key, child in props.children():
            if key in self.NESTED_PARAMETERS:
                continue
            kind = registry.kind_of(child.get("type"))
            if kind == "bsdf":
                self.bsdf = (key, child)
            elif kind == "emitter":
                self.emitter = (key, child)
            elif kind == "sensor":
                self.sensor = (key, child)
            elif kind == "medium":
                if key not in ("interior", "exterior"):
                    raise props.error(f"a medium is bound as 'interior' or 'exterior' "
                                      f"(got '{key}')")
                self.media[key] = (key, child)
            else:
                raise props.error(f"unexpected nested plugin '{child.get('type')}'")

    def init_container(self, props) -> None:
        """``__init__`` of a shape whose nested plugins are not a BSDF, emitter, sensor or
        media (a shapegroup's shapes, an instance's group): its declared parameters,
        and none of those."""
        Plugin.__init__(self, props)
        self.flip_normals = False
        self.bsdf = self.emitter = self.sensor = None
        self.media = {}

    @property
    def flip(self) -> float:
        return -1.0 if self.flip_normals else 1.0

    # --- host side -------------------------------------------------------------------
    def bbox(self) -> tuple[np.ndarray, np.ndarray]:
        """(lower, upper) corners of an axis-aligned box around the shape."""
        raise NotImplementedError

    def surface_area(self) -> float:
        raise NotImplementedError

    # --- kernels of analytic shapes --------------------------------------------------
    # Each analytic shape declares ``inv_area`` (1 / surface area), a float.

    def ray_t(self, ray, maxt: Float) -> Float:
        """Distance to the nearest hit in (0, maxt), or inf."""
        raise NotImplementedError

    def surface(self, ray, t: Float, active) -> dict:
        """The interaction at ``ray(t)``: a dict of ``p``, ``n``, ``sh_n``, ``uv``,
        ``dp_du``, ``dp_dv`` (normals flipped as the shape says)."""
        raise NotImplementedError

    def sample_position(self, u: Array2f, active) -> tuple[Array3f, Array3f, Array2f, Float]:
        """(p, n, uv, pdf per area): a point uniformly distributed on the surface, with
        the normal and the uv an intersection there would report."""
        raise NotImplementedError

    def sample_direction(self, ref_p: Array3f, u: Array2f, active):
        """(p, n, uv, pdf per solid angle at ``ref_p``) of a point on the shape; by
        default a uniform point by area (Mitsuba's ``Shape::sample_direction``)."""
        p, n, uv, pdf_a = self.sample_position(u, active)
        return p, n, uv, area_to_solid_angle(pdf_a, ref_p, p, n)

    def pdf_direction(self, ref_p: Array3f, p: Array3f, n: Array3f, active) -> Float:
        """The density per solid angle with which :meth:`sample_direction` from
        ``ref_p`` yields the point ``p`` (normal ``n``)."""
        return area_to_solid_angle(Float(scalar(self.inv_area)), ref_p, p, n)
