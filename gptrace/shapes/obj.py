"""``obj``: a Wavefront OBJ mesh (``gptrace.readers.obj``); ``flip_tex_coords``
defaults to true, as in Mitsuba."""
from __future__ import annotations

from gptrace.readers.obj import read_obj
from gptrace.registry import register

from .mesh import Mesh, mesh_file


@register("shape", "obj")
class Obj(Mesh):
    FLIP_TEX_COORDS = True

    def read(self, props):
        return read_obj(mesh_file(props))
