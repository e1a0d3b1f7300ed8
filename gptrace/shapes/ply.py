"""``ply``: a Stanford PLY mesh, ASCII or binary (``gptrace.readers.ply``);
``flip_tex_coords`` defaults to false, as in Mitsuba."""
from __future__ import annotations

from gptrace.readers.ply import read_ply
from gptrace.registry import register

from .mesh import Mesh, mesh_file


@register("shape", "ply")
class Ply(Mesh):
    FLIP_TEX_COORDS = False

    def read(self, props):
        return read_ply(mesh_file(props))
