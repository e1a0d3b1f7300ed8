"""Scene assembly: a :class:`~gptrace.scene.Scene` from a Mitsuba 3 scene (XML or dict).

Both inputs go through one path: XML is first parsed into the dict format that
``mitsuba.load_dict`` accepts (``gptrace.readers.xml``); then every plugin dict is built
by its registered class (``gptrace.registry``) from its
:class:`~gptrace.properties.Properties`, and the shapes, BSDFs and emitters are bound
together here. Every error names the file (and line, for XML), the plugin and the value.
"""
from __future__ import annotations

import os

from . import registry
from .core import variant as variants
from .errors import SceneError
from .limits import MAX_NESTING
from .properties import VALUE_TYPES, SceneContext, where
from .scene import Scene


def _kind_of(d: dict) -> str | None:
    tag = d.get("__tag__")
    return tag if tag in registry.KINDS else registry.kind_of(d.get("type"))


def check_structure(scene: dict, source: str = "<dict>") -> None:
    """Reject, before any pass recurses into it, a scene dict with a non-string key,
    ``type`` or ``id``, a dict that contains itself, or nesting deeper than
    :data:`~gptrace.limits.MAX_NESTING`."""
    path, done = set(), set()

    def visit(d: dict, key: str, depth: int):
        here = where(d, f"{source}: {key!r}")
        if depth > MAX_NESTING:
            raise SceneError(f"{here}: plugins nested deeper than {MAX_NESTING} levels")
        path.add(id(d))
        for k, v in d.items():
            if not isinstance(k, str):
                raise SceneError(f"{here}: key {k!r} is not a string")
            if k in ("type", "id") and not isinstance(v, str):
                raise SceneError(f"{here}: '{k}' must be a string (got {v!r})")
            if isinstance(v, dict) and not k.startswith("__"):
                if id(v) in path:
                    raise SceneError(f"{here}: entry {k!r} contains itself (a cycle of dicts)")
                if id(v) not in done:
                    visit(v, k, depth + 1)
        path.discard(id(d))
        done.add(id(d))

    visit(scene, "scene", 0)


def unsupported_plugins(scene: dict, source: str = "<dict>") -> list[str]:
    """Every plugin in ``scene`` (recursively) that gptrace cannot build, as
    "<where>: <kind> '<type>'" strings, so one error can name them all."""
    found = []

    def visit(d: dict, key: str):
        t = d.get("type")
        if t not in VALUE_TYPES and t != "scene":
            kind = _kind_of(d)
            if kind is None or registry.plugin_class(kind, t) is None:
                found.append(f"{where(d, f'{source}: {key!r}')}: {kind or 'plugin'} '{t}'")
        for k, v in d.items():
            if isinstance(v, dict) and "type" in v and not k.startswith("__"):
                visit(v, k)

    visit(scene, "scene")
    return found


class _Assembly:
    """The plugins of one scene as they are built, and how they are bound."""

    def __init__(self, ctx: SceneContext):
        self.ctx = ctx
        self.integrator = None
        self.sensors = []       # in the scene's order, those nested in shapes included
        self.meters = []        # (sensor, shape index) of the sensors shapes carry
        self.top_declared = []  # top-level films, samplers, rfilters: (kind, key, dict)
        self.shapes, self.shape_bsdf, self.emitters, self.shape_emitter = [], [], [], []
        self.bsdfs = []
        self.media, self.medium_index = [], {}  # media; id(dict) -> index, shared by refs
        self.shape_media = []   # (interior, exterior) medium index per shape
        self.top_area = []      # top-level emitters that need a shape: (key, dict)
        self.default_bsdf = {}  # reflectance -> BSDF
        self.groups = set()     # id() of the shapegroups whose shapes were added

    def add(self, key: str, d: dict) -> None:
        ctx, source = self.ctx, self.ctx.source
        kind = _kind_of(d)
        if kind is None and d.get("type") == "ref":
            return
        if kind == "sensor":
            sensor = ctx.build(d, "sensor", key)
            if getattr(sensor, "on_shape", False):
                raise SceneError(f"{where(d, source)}: a '{d.get('type')}' sensor must be "
                                 "nested in the shape it measures")
            self.sensors.append(sensor)
        elif kind == "integrator":
            self.integrator = ctx.build(d, "integrator", key)
        elif kind == "shape":
            if d.get("type") == "shapegroup":
                from gptrace.shapes.shapegroup import shared_group
                self.add_group(shared_group(ctx, key, d))  # its instances place it
                return
            self.add_shape(ctx.build(d, "shape", key))
        elif kind == "emitter":
            cls = registry.plugin_class("emitter", d.get("type"))
            if getattr(cls, "on_shape", False):  # area, directionalarea
                self.top_area.append((key, d))  # bound where a shape references it
                return
            self.emitters.append(ctx.build(d, "emitter", key))
        elif kind == "bsdf":
            self.bsdfs.append(ctx.build(d, "bsdf", key))  # declared for reference by id
        elif kind == "texture":
            ctx.build(d, "texture", key)  # declared for reference by id: checked here
        elif kind == "medium":
            self.medium((key, d))  # declared for reference by id
        elif kind in ("film", "sampler", "rfilter"):
            self.top_declared.append((kind, key, d))  # built where a sensor references it
        else:
            raise SceneError(f"{where(d, source)}: unknown plugin type '{d.get('type')}'")

    def add_group(self, group) -> None:
        """A shapegroup's shapes, once, as scene shapes that only instances place (their
        BSDFs and media are bound as any shape's)."""
        if id(group) not in self.groups:
            self.groups.add(id(group))
            for shape in group.shapes:
                self.add_shape(shape)

    def add_shape(self, shape) -> None:
        ctx = self.ctx
        if getattr(shape, "is_merge", False):
            for member in shape.shapes:   # the merge hands on its (merged) shapes
                self.add_shape(member)
            return
        if getattr(shape, "is_instance", False):
            self.add_group(shape.group)
        if shape.bsdf is not None:
            bsdf = ctx.build(shape.bsdf[1], "bsdf", shape.bsdf[0])
        else:
            # Mitsuba's default BSDF (src/render/shape.cpp): diffuse with reflectance
            # 0.5, or 0 on a shape that carries an emitter (a light does not reflect).
            rho = 0.0 if shape.emitter is not None else 0.5
            if rho not in self.default_bsdf:
                self.default_bsdf[rho] = ctx.build({"type": "diffuse", "reflectance": rho},
                                                   "bsdf", "bsdf")
            bsdf = self.default_bsdf[rho]
        self.shape_emitter.append(-1)
        if shape.emitter is not None:
            key, d = shape.emitter
            emitter = ctx.build(d, "emitter", key)
            try:
                emitter.attach(len(self.shapes), None)
            except ValueError as e:
                raise SceneError(f"{where(d, ctx.source)}: {e}") from None
            self.shape_emitter[-1] = len(self.emitters)
            self.emitters.append(emitter)
        if shape.sensor is not None:
            sensor = ctx.build(shape.sensor[1], "sensor", shape.sensor[0])
            if getattr(sensor, "on_shape", False):
                self.meters.append((sensor, len(self.shapes)))
            self.sensors.append(sensor)
        self.shapes.append(shape)
        self.shape_bsdf.append(bsdf)
        self.shape_media.append(tuple(self.medium(shape.media.get(side))
                                      for side in ("interior", "exterior")))

    def medium(self, entry) -> int:
        """The index of the medium of a (key, dict) entry, built once per dict, so
        that every reference to it is the same medium; NO_MEDIUM for None."""
        from gptrace.media.medium import NO_MEDIUM
        if entry is None:
            return NO_MEDIUM
        key, d = entry
        if id(d) not in self.medium_index:
            self.medium_index[id(d)] = len(self.media)
            self.media.append(self.ctx.build(d, "medium", key))
        return self.medium_index[id(d)]

    def check_top_area(self) -> None:
        for key, d in self.top_area:
            if d.get("id", key) not in self.ctx.referenced:
                raise SceneError(f"{where(d, self.ctx.source)}: the {d.get('type')} emitter "
                                 f"'{d.get('id', key)}' is not attached to any shape: nest "
                                 "it in a shape, or reference it from one by its id")
            self.ctx.build(d, "emitter", key)  # its parameters are checked all the same
        for kind, key, d in self.top_declared:
            if d.get("id", key) not in self.ctx.referenced:
                raise SceneError(f"{where(d, self.ctx.source)}: the {kind} "
                                 f"'{d.get('id', key)}' is not used: nest it in a "
                                 f"{'film' if kind == 'rfilter' else 'sensor'}, or "
                                 "reference it from one by its id")


def load_dict(scene: dict, source: str = "<dict>", variant: str | None = None) -> Scene:
    """A :class:`Scene` from a Mitsuba-style scene dict (what ``mitsuba.load_dict`` takes),
    in ``variant`` (``rgb``, ``spectral``, ``mono``; None: the current one,
    :mod:`gptrace.core.variant`), which its renders use."""
    if variant is not None:
        with variants.using(variant):
            return load_dict(scene, source)
    from gptrace.lights.emitter import EmitterTable
    from gptrace.materials.bsdf import BSDFTable
    from gptrace.media.medium import MediumTable
    from gptrace.shapes.group import ShapeGroup

    if not isinstance(scene, dict) or scene.get("type") != "scene":
        raise SceneError(f"{source}: expected a dict with type 'scene'")
    check_structure(scene, source)
    missing = unsupported_plugins(scene, source)
    if missing:
        raise SceneError(f"{source}: the scene uses plugin(s) gptrace does not support yet:\n  "
                         + "\n  ".join(missing) + "\ngptrace supports: " + "; ".join(
                             f"{k} {', '.join(ns)}" for k, ns in registry.supported().items() if ns))
    ctx = SceneContext(scene, source)
    a = _Assembly(ctx)
    for key, value in scene.items():
        if key in ("type", "id") or key.startswith("__"):
            continue
        if not isinstance(value, dict) or "type" not in value:
            raise SceneError(f"{source}: top-level entry '{key}' is not a plugin dict "
                             f"(got {value!r})")
        a.add(key, value)
    a.check_top_area()
    # Mitsuba's defaults: a perspective sensor at the origin, the path integrator.
    sensors = a.sensors or [ctx.build({"type": "perspective"}, "sensor", "sensor")]
    integrator = a.integrator or ctx.build({"type": "path"}, "integrator", "integrator")

    shapes = ShapeGroup(a.shapes)
    # Textures that read the meshes' attributes (mesh_attribute) get the merged buffers,
    # the scene's and the shapegroups' (seen through their instances).
    for plugin in list(ctx.built.values()):
        if hasattr(plugin, "bind_meshes"):
            plugin.bind_meshes(shapes.meshes, shapes.instances)
    for shape_index, e_index in enumerate(a.shape_emitter):
        if e_index >= 0:
            a.emitters[e_index].attach(shape_index, shapes)
    for meter, shape_index in a.meters:
        meter.attach(shape_index, shapes)
    bbox = shapes.bbox()
    for e in a.emitters:
        e.set_scene(bbox)
    for s in sensors:
        s.set_scene(bbox)
    try:
        emitters = EmitterTable(a.emitters, a.shape_emitter)
    except ValueError as e:
        raise SceneError(f"{source}: {e}") from None
    sensor_media = [a.medium(s.medium) for s in sensors]
    return Scene(camera=sensors[0], film=sensors[0].film, sampler=sensors[0].sampler,
                 integrator=integrator, shapes=shapes,
                 bsdfs=BSDFTable(a.bsdfs + a.shape_bsdf, a.shape_bsdf),
                 emitters=emitters, source=source,
                 media=MediumTable(a.media, a.shape_media, sensor_media[0]),
                 sensors=sensors, sensor_media=sensor_media, variant=variants.variant())


def load_plugin(d: dict, kind: str | None = None, source: str = "<dict>"):
    """One plugin from its dict, as ``mitsuba.load_dict`` builds one:
    ``load_plugin({"type": "diffuse", "reflectance": 0.3})``."""
    if not isinstance(d, dict):
        raise SceneError(f"{source}: a plugin is a dict (got {type(d).__name__})")
    check_structure(d, source)
    kind = kind or _kind_of(d)
    if kind is None:
        raise SceneError(f"{source}: unknown plugin type '{d.get('type')}'")
    return SceneContext({}, source).build(d, kind, d.get("type"))


def load_file(path, variant: str | None = None, **params) -> Scene:
    """A :class:`Scene` from a Mitsuba 3 XML file, in ``variant`` (as :func:`load_dict`);
    ``params`` override its ``<default>``s."""
    from .readers.xml import load_xml
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise SceneError(f"{path}: scene file not found")
    return load_dict(load_xml(path, **params), source=path, variant=variant)


def load(scene=None, variant: str | None = None, **params) -> Scene:
    """Load a scene given as a dict, an XML path, a built-in scene name, or None for the
    built-in Cornell box, in ``variant`` (as :func:`load_dict`)."""
    from gptrace.scenes import resolve
    try:
        scene = resolve(scene)
    except FileNotFoundError as e:
        raise SceneError(str(e.args[0])) from None
    if isinstance(scene, dict):
        return load_dict(scene, variant=variant)
    return load_file(scene, variant=variant, **params)
