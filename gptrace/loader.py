"""Build a gptrace :class:`~gptrace.scene.Scene` from a Mitsuba 3 scene (XML file or dict).

Both inputs go through one path: XML is first parsed into the dict format that
``mitsuba.load_dict`` accepts (``gptrace.scene_xml``), then every plugin dict is turned
into gptrace objects here. Each plugin reads its parameters through :class:`Props`, which
records what was read: a parameter nobody read is an error, so nothing is silently
ignored. Every error names the file (and line, for XML), the plugin and the value.
"""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from . import mesh as meshlib
from .camera import FOV_AXES, PerspectiveCamera, x_fov
from .errors import SceneError
from .film import Film
from .filters import FILTERS, BoxFilter, GaussianFilter
from .geometry import DISK, MESH, SPHERE, Geometry, ShapeDesc
from .samplers import IndependentSampler
from .scene import Scene
from .spectrum import constant_spectrum_to_rgb, read_spd, spectrum_to_rgb
from .transform import Transform

SUPPORTED = {
    "integrator": ["path"],
    "sensor": ["perspective"],
    "film": ["hdrfilm"],
    "rfilter": sorted(FILTERS),
    "sampler": ["independent"],
    "shape": ["sphere", "rectangle", "cube", "disk", "obj", "ply", "serialized"],
    "bsdf": ["diffuse", "twosided"],
    "emitter": ["area", "point", "constant"],
}
# The category of a plugin type, for types that may appear without context.
CATEGORY = {t: c for c, ts in SUPPORTED.items() for t in ts}
KNOWN_ELSEWHERE = {
    # Mitsuba plugins gptrace does not implement yet, by category, for clear messages.
    "integrator": "direct volpath volpathmis aov depth moment ptracer prb stokes",
    "bsdf": "conductor roughconductor dielectric roughdielectric thindielectric plastic "
            "roughplastic principled principledthin blendbsdf mask null bumpmap normalmap "
            "measured pplastic polarizer hair coating",
    "emitter": "envmap spot directional projector directionalarea",
    "shape": "cylinder sdfgrid bsplinecurve linearcurve ellipsoids instance shapegroup",
    "sensor": "thinlens orthographic radiancemeter irradiancemeter distant batch",
    "sampler": "stratified multijitter orthogonal ldsampler",
    "rfilter": "mitchell catmullrom lanczos",
    "texture": "bitmap checkerboard mesh_attribute volume",
}


def _where(d: dict, default: str) -> str:
    return d.get("__where__", default) if isinstance(d, dict) else default


class Props:
    """Typed, read-tracked access to one plugin dict."""

    def __init__(self, d: dict, category: str, ctx: "_Context", key: str):
        self.d = d
        self.category = category
        self.type = d.get("type")
        self.ctx = ctx
        self.where = _where(d, f"{ctx.source}: '{key}'")
        self.read = {"type", "id"}

    def error(self, msg: str) -> SceneError:
        return SceneError(f"{self.where}: {self.category} '{self.type}': {msg}")

    def has(self, name: str) -> bool:
        return name in self.d

    def raw(self, name: str, default=None):
        self.read.add(name)
        return self.d.get(name, default)

    def float(self, name: str, default=None) -> float:
        v = self.raw(name, default)
        if v is None:
            raise self.error(f"missing required parameter '{name}'")
        try:
            f = float(v)
        except (TypeError, ValueError):
            raise self.error(f"parameter '{name}' must be a number (got {v!r})") from None
        if not np.isfinite(f):
            raise self.error(f"parameter '{name}' must be finite (got {v!r})")
        return f

    def int(self, name: str, default=None) -> int:
        v = self.raw(name, default)
        if isinstance(v, bool) or v is None or float(v) != int(float(v)):
            raise self.error(f"parameter '{name}' must be an integer (got {v!r})")
        return int(float(v))

    def bool(self, name: str, default=False) -> bool:
        v = self.raw(name, default)
        if isinstance(v, (bool, np.bool_)):
            return bool(v)
        if isinstance(v, str) and v.lower() in ("true", "false"):
            return v.lower() == "true"
        raise self.error(f"parameter '{name}' must be a boolean (got {v!r})")

    def string(self, name: str, default=None) -> str:
        v = self.raw(name, default)
        if not isinstance(v, str):
            raise self.error(f"parameter '{name}' must be a string (got {v!r})")
        return v

    def vector(self, name: str, default=None) -> np.ndarray:
        v = self.raw(name, default)
        try:
            a = np.asarray(v, dtype=np.float64).reshape(-1)
        except (TypeError, ValueError):
            a = np.zeros(0)
        if a.size == 1:
            a = np.repeat(a, 3)
        if a.size != 3 or not np.all(np.isfinite(a)):
            raise self.error(f"parameter '{name}' must be a 3-vector (got {v!r})")
        return a

    def transform(self, name: str) -> np.ndarray:
        v = self.raw(name)
        if v is None:
            return np.eye(4)
        try:
            return Transform.coerce(v).matrix
        except Exception as e:
            raise self.error(f"parameter '{name}' is not a transform ({e})") from None

    def color(self, name: str, default, kind: str) -> np.ndarray:
        """An RGB from a float, an rgb, a spectrum or a 3-list (``kind``: 'reflectance'
        or 'emission', as in gptrace.spectrum)."""
        v = self.raw(name, default)
        try:
            rgb = self.ctx.color(v, kind)
        except SceneError:
            raise
        except (TypeError, ValueError, OSError) as e:
            raise self.error(f"parameter '{name}': {e}") from None
        if not np.all(np.isfinite(rgb)):
            raise self.error(f"parameter '{name}' is not finite (got {v!r})")
        if kind == "reflectance" and (np.any(rgb < 0) or np.any(rgb > 1)):
            raise self.error(f"parameter '{name}' is a reflectance and must lie in [0, 1] "
                             f"(got {np.round(rgb, 6).tolist()})")
        return rgb

    def children(self):
        """(key, dict) of nested plugin dicts, references resolved."""
        out = []
        for k, v in self.d.items():
            if k.startswith("__") or not isinstance(v, dict) or "type" not in v:
                continue
            self.read.add(k)
            out.append((k, self.ctx.resolve(v)))
        return out

    def finish(self) -> None:
        unread = [k for k in self.d if k not in self.read and not k.startswith("__")]
        if unread:
            raise self.error(f"unsupported parameter(s) {', '.join(repr(k) for k in unread)}"
                             " (gptrace would otherwise ignore them)")


class _Context:
    def __init__(self, root: dict, source: str):
        self.root = root
        self.source = source
        self.by_id = {}
        for k, v in root.items():
            if isinstance(v, dict) and "type" in v:
                self.by_id[v.get("id", k)] = v
                self.by_id.setdefault(k, v)

    def resolve(self, v: dict) -> dict:
        if v.get("type") == "ref":
            ref = v.get("id")
            if ref not in self.by_id:
                raise SceneError(f"{_where(v, self.source)}: reference to unknown id {ref!r}")
            return self.by_id[ref]
        return v

    def color(self, v, kind: str) -> np.ndarray:
        if isinstance(v, dict):
            t = v.get("type")
            if t == "rgb":
                return np.broadcast_to(np.asarray(v["value"], np.float64).reshape(-1), (3,)).copy()
            if t == "spectrum":
                if "filename" in v:
                    wl, val = read_spd(v["filename"])
                    return spectrum_to_rgb(wl, val, kind)
                value = v.get("value")
                if np.ndim(value) == 0:
                    return constant_spectrum_to_rgb(float(value), kind)
                pairs = np.asarray(value, np.float64).reshape(-1, 2)
                return spectrum_to_rgb(pairs[:, 0], pairs[:, 1], kind)
            if t == "d65":
                return np.full(3, float(v.get("scale", 1.0)))
            raise SceneError(f"{_where(v, self.source)}: texture or spectrum type {t!r} is "
                             f"not supported (gptrace supports rgb, spectrum, d65 and floats)")
        a = np.asarray(v, dtype=np.float64).reshape(-1)
        if a.size == 1:
            return np.repeat(a, 3)
        if a.size == 3:
            return a
        raise ValueError(f"expected a float, an rgb or a spectrum (got {v!r})")


# ---------------------------------------------------------------------------------------
# Plugins
# ---------------------------------------------------------------------------------------

def _check_type(d: dict, category: str, ctx: _Context, key: str) -> Props:
    props = Props(d, category, ctx, key)
    t = props.type
    if t not in SUPPORTED[category]:
        hint = ""
        if t in KNOWN_ELSEWHERE.get(category, "").split():
            hint = " (a Mitsuba plugin gptrace does not implement yet)"
        raise SceneError(f"{props.where}: unsupported {category} plugin '{t}'{hint}; "
                         f"gptrace supports: {', '.join(SUPPORTED[category])}")
    return props


def _rfilter(d, ctx, key):
    p = _check_type(d, "rfilter", ctx, key)
    if p.type == "box":
        f = BoxFilter()
    elif p.type == "tent":
        f = FILTERS["tent"](p.float("radius", 1.0))
    else:
        f = GaussianFilter(p.float("stddev", 0.5))
    p.finish()
    return f


def _film(d, ctx, key):
    p = _check_type(d, "film", ctx, key)
    width, height = p.int("width", 768), p.int("height", 576)
    if width < 1 or height < 1:
        raise p.error(f"width and height must be >= 1 (got {width}x{height})")
    fmt = p.string("pixel_format", "rgb").lower()
    if fmt not in ("rgb", "rgba"):
        raise p.error(f"pixel_format '{fmt}' is not supported (rgb, rgba)")
    comp = p.string("component_format", "float16").lower()
    if comp not in ("float16", "float32"):
        raise p.error(f"component_format '{comp}' is not supported (float16, float32)")
    ff = p.string("file_format", "openexr").lower()
    if ff not in ("openexr", "exr"):
        raise p.error(f"file_format '{ff}' is not supported (gptrace writes OpenEXR)")
    for name in ("crop_offset_x", "crop_offset_y"):
        if p.has(name) and p.int(name) != 0:
            raise p.error(f"'{name}' (film cropping) is not supported")
    for name, full in (("crop_width", width), ("crop_height", height)):
        if p.has(name) and p.int(name) != full:
            raise p.error(f"'{name}' (film cropping) is not supported")
    if p.has("sample_border") and p.bool("sample_border"):
        raise p.error("sample_border=true is not supported")
    rfilter = None
    for k, child in p.children():
        if child.get("type") in SUPPORTED["rfilter"] or k == "rfilter":
            rfilter = _rfilter(child, ctx, k)
        else:
            raise p.error(f"unexpected nested plugin '{child.get('type')}'")
    p.finish()
    # pixel_format and component_format only shape Mitsuba's output file; gptrace checks
    # them and always writes RGB float32 EXR with standard errors.
    return Film(width, height, rfilter if rfilter is not None else GaussianFilter())


def _sampler(d, ctx, key):
    p = _check_type(d, "sampler", ctx, key)
    n = p.int("sample_count", 4)
    if n < 1:
        raise p.error(f"sample_count must be >= 1 (got {n})")
    s = IndependentSampler(n, p.int("seed", 0))
    p.finish()
    return s


def _sensor(d, ctx, key):
    p = _check_type(d, "sensor", ctx, key)
    film, sampler = None, None
    for k, child in p.children():
        cat = child.get("type")
        if cat in SUPPORTED["film"] or k == "film":
            film = _film(child, ctx, k)
        elif cat in SUPPORTED["sampler"] or k == "sampler" or \
                cat in KNOWN_ELSEWHERE["sampler"].split():
            sampler = _sampler(child, ctx, k)
        else:
            raise p.error(f"unexpected nested plugin '{cat}'")
    film = film or Film(768, 576, GaussianFilter())
    sampler = sampler or IndependentSampler()
    if p.has("fov") and p.has("focal_length"):
        raise p.error("give either 'fov' or 'focal_length', not both")
    axis = p.string("fov_axis", "x").lower()
    if axis not in FOV_AXES:
        raise p.error(f"fov_axis '{axis}' is not one of {', '.join(FOV_AXES)}")
    if p.has("fov"):
        fov = p.float("fov")
    else:
        # Mitsuba: a focal length (default 50mm) on a 36 x 24 mm frame gives a
        # diagonal field of view.
        fl = str(p.raw("focal_length", "50mm")).strip()
        try:
            f_mm = float(fl[:-2] if fl.endswith("mm") else fl)
        except ValueError:
            raise p.error(f"focal_length {fl!r} is not a length like '50mm'") from None
        fov = float(np.degrees(2 * np.arctan(np.hypot(36.0, 24.0) / (2 * f_mm))))
        axis = "diagonal"
    if not 0 < fov < 180:
        raise p.error(f"fov must lie in (0, 180) degrees (got {fov})")
    near, far = p.float("near_clip", 0.01), p.float("far_clip", 10000.0)
    p.raw("focus_distance")  # a pinhole has no focus: read and, as in Mitsuba, unused
    for name in ("principal_point_offset_x", "principal_point_offset_y",
                 "shutter_open", "shutter_close"):
        if p.has(name) and p.float(name) != 0:
            raise p.error(f"'{name}' other than 0 is not supported")
    to_world = p.transform("to_world")
    p.finish()
    try:
        cam = PerspectiveCamera(to_world, x_fov(fov, axis, film.width, film.height),
                                film.width, film.height, near, far)
    except ValueError as e:
        raise p.error(str(e)) from None
    return cam, film, sampler


def _integrator(d, ctx, key):
    from gptrace.integrators.path import PathIntegrator
    p = _check_type(d, "integrator", ctx, key)
    try:
        integ = PathIntegrator(p.int("max_depth", -1), p.int("rr_depth", 5),
                               p.bool("hide_emitters", False))
    except ValueError as e:
        raise p.error(str(e)) from None
    p.finish()
    return integ


def _bsdf(d, ctx, key, materials: list) -> tuple[int, int]:
    """Add the material(s) of a bsdf dict; returns (front id, back id or -1)."""
    from gptrace.materials.diffuse import Diffuse
    p = _check_type(d, "bsdf", ctx, key)
    if p.type == "diffuse":
        m = Diffuse(p.color("reflectance", 0.5, "reflectance"))
        p.finish()
        materials.append(m)
        return len(materials) - 1, -1
    # twosided: one nested BSDF for both sides, or two (front, back).
    nested = p.children()
    if len(nested) not in (1, 2):
        raise p.error(f"needs one or two nested BSDFs (got {len(nested)})")
    ids = []
    for k, child in nested:
        if child.get("type") == "twosided":
            raise p.error("a twosided BSDF cannot nest another twosided BSDF")
        front, _ = _bsdf(child, ctx, k, materials)
        ids.append(front)
    p.raw("allow_transmission")
    p.finish()
    return ids[0], ids[-1]


def _emitter(d, ctx, key):
    from gptrace.materials.area import AreaLight
    from gptrace.materials.constant import ConstantLight
    from gptrace.materials.point import PointLight
    p = _check_type(d, "emitter", ctx, key)
    if p.type == "area":
        if p.has("to_world"):
            raise p.error("an area emitter takes its placement from its shape; "
                          "it may not have a to_world")
        e = AreaLight(p.color("radiance", 1.0, "emission"))
    elif p.type == "point":
        if p.has("position") and p.has("to_world"):
            raise p.error("give either 'position' or 'to_world', not both")
        pos = p.vector("position") if p.has("position") else p.transform("to_world")[:3, 3]
        e = PointLight(pos, p.color("intensity", 1.0, "emission"))
    else:
        e = ConstantLight(p.color("radiance", 1.0, "emission"))
    if p.has("sampling_weight") and p.float("sampling_weight") != 1.0:
        raise p.error("sampling_weight other than 1 is not supported")
    p.finish()
    for name, rgb in (("radiance", getattr(e, "radiance", None)),
                      ("intensity", getattr(e, "intensity", None))):
        if rgb is not None and np.any(rgb < 0):
            raise p.error(f"{name} must be non-negative (got {rgb.tolist()})")
    return e


def _file(p: Props) -> str:
    fn = p.string("filename")
    path = Path(fn)
    if not path.is_file():
        raise p.error(f"mesh file '{fn}' not found")
    return str(path)


def _shape(d, ctx, key) -> tuple[ShapeDesc, dict | None, dict | None]:
    p = _check_type(d, "shape", ctx, key)
    flip = p.bool("flip_normals", False)
    t = p.type
    if t == "sphere":
        m = p.transform("to_world")
        center, radius = p.vector("center", (0, 0, 0)), p.float("radius", 1.0)
        if radius <= 0:
            raise p.error(f"radius must be positive (got {radius})")
        lin = m[:3, :3]
        s = np.linalg.norm(lin, axis=0)
        if not np.allclose(s, s[0], rtol=1e-4) or \
                not np.allclose(lin.T @ lin, s[0] ** 2 * np.eye(3), atol=1e-4 * s[0] ** 2):
            raise p.error("to_world of a sphere may only rotate, scale uniformly and translate")
        desc = ShapeDesc(SPHERE, where=p.where, flip_normals=flip,
                         center=m[:3, :3] @ center + m[:3, 3], radius=radius * s[0])
    elif t == "disk":
        desc = ShapeDesc(DISK, where=p.where, flip_normals=flip, to_world=p.transform("to_world"))
    else:
        m = p.transform("to_world")
        face_normals = p.bool("face_normals", False)
        flip_uv = False
        try:
            if t == "rectangle":
                data = meshlib.rectangle_mesh()
            elif t == "cube":
                data = meshlib.cube_mesh()
            elif t == "obj":
                from .obj import read_obj
                flip_uv = p.bool("flip_tex_coords", True)
                data = read_obj(_file(p))
            elif t == "ply":
                from .ply import read_ply
                flip_uv = p.bool("flip_tex_coords", False)
                data = read_ply(_file(p))
            else:
                from .serialized import read_serialized
                data = read_serialized(_file(p), p.int("shape_index", 0))
        except SceneError:
            raise
        except (OSError, ValueError, EOFError) as e:
            raise p.error(str(e)) from None
        if data.face_count == 0:
            raise p.error("the mesh has no triangles")
        data = meshlib.finalize(data, m, face_normals, flip, flip_uv)
        desc = ShapeDesc(MESH, where=p.where, flip_normals=flip, positions=data.positions,
                         faces=np.asarray(data.faces, np.int64), normals=data.normals)
    bsdf, emitter = None, None
    for k, child in p.children():
        ctype = child.get("type")
        if ctype in SUPPORTED["bsdf"] or ctype in KNOWN_ELSEWHERE["bsdf"].split():
            bsdf = (child, k)
        elif ctype in SUPPORTED["emitter"] or ctype in KNOWN_ELSEWHERE["emitter"].split():
            emitter = (child, k)
        else:
            raise p.error(f"unexpected nested plugin '{ctype}'")
    p.finish()
    return desc, bsdf, emitter


# ---------------------------------------------------------------------------------------

VALUE_TYPES = {"rgb", "spectrum", "ref", "d65"}


def _category_of(d: dict) -> str | None:
    cat = d.get("__tag__")
    if cat in SUPPORTED or cat == "texture":
        return cat
    t = d.get("type")
    if t in CATEGORY:
        return CATEGORY[t]
    for c, names in KNOWN_ELSEWHERE.items():
        if t in names.split():
            return c
    return cat


def unsupported_plugins(scene: dict, source: str = "<dict>") -> list[str]:
    """Every plugin in ``scene`` (recursively) that gptrace cannot build, as
    "<where>: <category> '<type>'" strings, so one error can name them all."""
    found = []

    def visit(d: dict, key: str):
        t = d.get("type")
        if t not in VALUE_TYPES and t != "scene":
            cat = _category_of(d)
            if cat not in SUPPORTED or t not in SUPPORTED[cat]:
                found.append(f"{_where(d, f'{source}: {key!r}')}: {cat or 'plugin'} '{t}'")
        for k, v in d.items():
            if isinstance(v, dict) and "type" in v and not k.startswith("__"):
                visit(v, k)

    visit(scene, "scene")
    return found


def load_dict(scene: dict, source: str = "<dict>") -> Scene:
    """A :class:`Scene` from a Mitsuba-style scene dict (what ``mitsuba.load_dict`` takes)."""
    if not isinstance(scene, dict) or scene.get("type") != "scene":
        raise SceneError(f"{source}: expected a dict with type 'scene'")
    missing = unsupported_plugins(scene, source)
    if missing:
        raise SceneError(f"{source}: the scene uses plugin(s) gptrace does not support yet:\n  "
                         + "\n  ".join(missing) + "\ngptrace supports: " + "; ".join(
                             f"{c} {', '.join(ts)}" for c, ts in SUPPORTED.items()))
    ctx = _Context(scene, source)
    camera = film = sampler = integrator = None
    shapes, materials, emitters = [], [], []
    fronts, backs, shape_emitter = [], [], []
    default_bsdf = {}  # reflectance -> material id
    for key, value in scene.items():
        if key in ("type", "id") or key.startswith("__"):
            continue
        if not isinstance(value, dict) or "type" not in value:
            raise SceneError(f"{source}: top-level entry '{key}' is not a plugin dict "
                             f"(got {value!r})")
        t = value["type"]
        cat = value.get("__category__") or CATEGORY.get(t)
        if cat is None:
            for c, names in KNOWN_ELSEWHERE.items():
                if t in names.split():
                    cat = c
        if cat is None and t == "ref":
            continue
        if cat is None:
            raise SceneError(f"{_where(value, source)}: unknown plugin type '{t}'")
        if cat == "sensor":
            if camera is not None:
                raise SceneError(f"{_where(value, source)}: only one sensor is supported")
            camera, film, sampler = _sensor(value, ctx, key)
        elif cat == "integrator":
            integrator = _integrator(value, ctx, key)
        elif cat == "shape":
            desc, bsdf, emitter = _shape(value, ctx, key)
            if bsdf is None:
                # Mitsuba's default BSDF (src/render/shape.cpp): diffuse with reflectance
                # 0.5, or 0 on a shape that carries an emitter (a light does not reflect).
                rho = 0.0 if emitter is not None else 0.5
                if rho not in default_bsdf:
                    from gptrace.materials.diffuse import Diffuse
                    materials.append(Diffuse(rho))
                    default_bsdf[rho] = len(materials) - 1
                front, back = default_bsdf[rho], -1
            else:
                front, back = _bsdf(bsdf[0], ctx, bsdf[1], materials)
            shape_emitter.append(-1)
            if emitter is not None:
                e = _emitter(emitter[0], ctx, emitter[1])
                if e.name != "area":
                    raise SceneError(f"{_where(emitter[0], source)}: emitter '{e.name}' "
                                     "cannot be attached to a shape (use 'area')")
                e.shape = len(shapes)
                shape_emitter[-1] = len(emitters)
                emitters.append(e)
            shapes.append(desc)
            fronts.append(front)
            backs.append(back)
        elif cat == "emitter":
            e = _emitter(value, ctx, key)
            if e.name == "area":
                raise SceneError(f"{_where(value, source)}: an area emitter must be nested "
                                 "inside a shape")
            emitters.append(e)
        elif cat == "bsdf":
            # Declared for reference by id; checked now so errors point at the declaration.
            _bsdf(value, ctx, key, [])
        elif cat in ("film", "sampler", "rfilter"):
            raise SceneError(f"{_where(value, source)}: a {cat} must be nested in the sensor")
        else:
            raise SceneError(f"{_where(value, source)}: unsupported {cat} plugin '{t}'; "
                             f"gptrace supports: {', '.join(SUPPORTED.get(cat, []))}")
    if camera is None:
        # Mitsuba's default sensor: perspective, default film and sampler, at the origin.
        camera, film, sampler = _sensor({"type": "perspective"}, ctx, "sensor")
    if integrator is None:
        integrator = _integrator({"type": "path"}, ctx, "integrator")

    from gptrace.materials.bsdf import BSDFTable
    from gptrace.materials.emitter import EmitterTable
    geometry = Geometry(shapes)
    lo, hi = _bounds(shapes)
    radius = float(np.linalg.norm(hi - lo) / 2) if np.all(hi >= lo) else 1.0
    try:
        em_table = EmitterTable(emitters, shape_emitter, geometry, radius)
    except ValueError as e:
        raise SceneError(f"{source}: {e}") from None
    return Scene(camera=camera, film=film, sampler=sampler, integrator=integrator,
                 geometry=geometry, bsdfs=BSDFTable(materials, fronts, backs),
                 emitters=em_table, source=source)


def _bounds(shapes: list[ShapeDesc]):
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for s in shapes:
        if s.kind == MESH:
            lo, hi = np.minimum(lo, s.positions.min(0)), np.maximum(hi, s.positions.max(0))
        elif s.kind == SPHERE:
            lo, hi = np.minimum(lo, s.center - s.radius), np.maximum(hi, s.center + s.radius)
        else:
            m = s.to_world
            c = np.array([[x, y, 0, 1] for x in (-1, 1) for y in (-1, 1)]) @ m.T
            lo, hi = np.minimum(lo, c[:, :3].min(0)), np.maximum(hi, c[:, :3].max(0))
    return lo, hi


def load_file(path, **params) -> Scene:
    """A :class:`Scene` from a Mitsuba 3 XML file; ``params`` override its ``<default>``s."""
    from .scene_xml import load_xml
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise SceneError(f"{path}: scene file not found")
    return load_dict(load_xml(path, **params), source=path)


def load(scene=None, **params) -> Scene:
    """Load a scene given as a dict, an XML path, or None for the built-in Cornell box."""
    if scene is None:
        from gptrace.scenes import default_scene_path
        scene = default_scene_path()
    if isinstance(scene, dict):
        return load_dict(scene)
    return load_file(scene, **params)
