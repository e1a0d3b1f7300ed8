"""``serialized``: one mesh of a Mitsuba ``.serialized`` file, chosen by
``shape_index`` (``gptrace.readers.serialized``)."""
from __future__ import annotations

from gptrace.readers.serialized import read_serialized
from gptrace.registry import register

from .mesh import Mesh, mesh_file


@register("shape", "serialized")
class Serialized(Mesh):
    def read(self, props):
        return read_serialized(mesh_file(props), props.int("shape_index", 0))
