"""Measured ``.bsdf`` files for the tests: the validation scenes' generator
(scenes/validation/make_bsdfs.py: the tensor file writer and the tabulated GGX), loaded
from its file, and files it writes with one thing wrong."""
from __future__ import annotations

import importlib.util
import struct

from gptrace.scenes import HERE

_spec = importlib.util.spec_from_file_location("make_bsdfs", HERE / "validation" / "make_bsdfs.py")
make_bsdfs = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(make_bsdfs)

ggx_fields = make_bsdfs.ggx_fields
write_tensor_file = make_bsdfs.write_tensor_file


def write(path, **kw):
    """A tabulated GGX (``ggx_fields(**kw)``) written to ``path``; returns it as str."""
    write_tensor_file(path, ggx_fields(**kw))
    return str(path)


def with_fields(path, change: dict, drop=()):
    """An isotropic file with the fields of ``change`` replaced and those of ``drop``
    left out."""
    fields = {k: v for k, v in ggx_fields().items() if k not in drop}
    write_tensor_file(path, {**fields, **change})
    return str(path)


def with_dtype_code(path, field: str, code: int):
    """An isotropic file whose field ``field`` declares the dtype code ``code``."""
    write(path)
    raw = bytearray(path.read_bytes())
    label = struct.pack("<H", len(field)) + field.encode()
    at = raw.index(label) + len(label) + 2
    raw[at] = code
    path.write_bytes(bytes(raw))
    return str(path)


def truncated(path, size: int):
    """An isotropic file cut off after ``size`` bytes."""
    write(path)
    path.write_bytes(path.read_bytes()[:size])
    return str(path)


#: The tensor files the tests write, by name: the writer's parameters.
FILES = {
    "iso": {},
    "iso-rough": {"alpha_x": 0.7, "n_theta_i": 4, "res": 9},
    "aniso-quarter": {"alpha_x": 0.15, "alpha_y": 0.45},
    "aniso-half": {"alpha_x": 0.4, "alpha_y": 0.2, "reduction": 2, "n_phi_i": 4},
    "aniso-full": {"alpha_x": 0.25, "alpha_y": 0.5, "reduction": 1, "n_phi_i": 5},
}
