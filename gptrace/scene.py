"""A loaded scene: the queries integrators make (intersection, emitters, BSDFs).

Built by ``gptrace.loader`` from a Mitsuba XML file or dict. The method names follow
Mitsuba's ``Scene`` so that integrators read the same in both renderers.
"""
from __future__ import annotations

import copy
from dataclasses import dataclass, field, replace

from .backend import Array2f, Array3f, Bool, Float, dr
from .core.interaction import Interaction, SurfaceInteraction
from .core.ray import Ray


@dataclass
class Scene:
    camera: object         # a sensor plugin (gptrace.sensors)
    film: object           # its film (gptrace.films)
    sampler: object        # its sampler (gptrace.samplers)
    integrator: object     # an integrator plugin (gptrace.integrators)
    shapes: object         # gptrace.shapes.group.ShapeGroup
    bsdfs: object          # gptrace.materials.bsdf.BSDFTable
    emitters: object       # gptrace.lights.emitter.EmitterTable
    source: str = "<dict>"
    media: object = None   # gptrace.media.medium.MediumTable (shapes' and sensor's media)
    sensors: list = field(default_factory=list)       # every sensor, in the scene's order
    sensor_media: list = field(default_factory=list)  # the medium index of each
    variant: str = "rgb"   # the variant it was loaded in (gptrace.core.variant)

    def for_sensor(self, index: int) -> Scene:
        """The scene as rendered by its sensor ``index`` (in the scene's order, a
        shape's sensor where the shape is; negative counts from the end, as
        ``mi.render(scene, sensor=index)``); sensor 0 is the one it renders by default."""
        sensors = self.sensors or [self.camera]
        count = len(sensors)
        if isinstance(index, bool) or not isinstance(index, int) or not -count <= index < count:
            raise IndexError(f"{self.source}: sensor {index!r} does not exist: the scene has "
                             f"{count} sensor{'s' if count != 1 else ''} (0 to {count - 1})")
        sensor = sensors[index]
        media = copy.copy(self.media)
        if media is not None and self.sensor_media:
            media.camera = self.sensor_media[index]
        return replace(self, camera=sensor, film=sensor.film, sampler=sensor.sampler,
                       media=media)

    def resize_film(self, width: int, height: int) -> None:
        """Render ``width`` x ``height`` pixels instead of the film's own size; the
        camera keeps its horizontal field of view, transform, clip planes, filter and
        sampler (``Sensor.set_film_size``)."""
        self.camera.set_film_size(width, height)

    # --- geometry ----------------------------------------------------------------------
    def ray_intersect(self, ray: Ray, active=True) -> SurfaceInteraction:
        return self.shapes.intersect(ray, active)

    def ray_test(self, ray: Ray, active=True) -> Bool:
        return self.shapes.occluded(ray, active)

    # --- emitters ----------------------------------------------------------------------
    def eval_emitter(self, si: SurfaceInteraction, active=True) -> Array3f:
        return self.emitters.eval(si, active)

    def pdf_emitter_direction(self, ref: Interaction, si: SurfaceInteraction,
                              active=True) -> Float:
        return self.emitters.pdf_direction(ref, si, active)

    def sample_emitter_direction(self, ref: Interaction, u: Array2f,
                                 test_visibility: bool = True, active=True):
        """(DirectionSample, Le/pdf), the weight zeroed if a shadow ray from ``ref`` to
        the sampled point is blocked."""
        ds, weight = self.emitters.sample_direction(ref, u, active)
        if test_visibility:
            active = Bool(active) & dr.any(weight != 0)
            blocked = self.ray_test(ref.spawn_ray_to(ds.p), active)
            weight = dr.select(blocked, 0.0, weight)
        return ds, weight
