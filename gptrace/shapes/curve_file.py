"""What the curve shapes (``linearcurve``, ``bsplinecurve``) share: their control points
from the properties, and what Mitsuba's curves refuse refused by name."""
from __future__ import annotations

import numpy as np

from gptrace.accel.box_bvh import BoxBVH
from gptrace.readers.curves import read_curves

from .primitive_cloud import PrimitiveCloud


def refuse_unsupported(props, name: str) -> None:
    """``flip_normals``, which Mitsuba's curves leave unread."""
    if props.has("flip_normals"):
        raise props.error(f"unsupported parameter(s) 'flip_normals' (Mitsuba's {name} "
                          f"does not read it)")


def refuse_sampling(shape, props, name: str) -> None:
    """An emitter or sensor: Mitsuba's curves have no area and cannot be sampled."""
    if shape.emitter is not None or shape.sensor is not None:
        raise props.error(f"an emitter or sensor on {name} is not supported (Mitsuba's "
                          f"{name} has no surface area and no sampling routines)")


def control_points(props, min_points: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(positions (N, 3) float32 moved by ``to_world``, radii (N,) float32 as in the
    file, index of each curve's first control point (C,)) of the file ``filename``."""
    try:
        points, firsts = read_curves(props.string("filename"), min_points)
    except (OSError, ValueError) as e:
        raise props.error(str(e)) from None
    m = props.transform("to_world")
    pos = (points[:, :3].astype(np.float64) @ m[:3, :3].T + m[:3, 3]).astype(np.float32)
    return pos, points[:, 3], firsts



def segment_starts(firsts: np.ndarray, count: int, span: int) -> np.ndarray:
    """Index of each segment's first control point (S,), in the file's order, of curves
    starting at control points ``firsts`` of ``count``, a segment spanning ``span``
    consecutive control points (2 for a linear curve, 4 for a cubic B-spline)."""
    ends = np.append(firsts[1:], count)
    return np.concatenate([np.arange(f, e - span + 1) for f, e in zip(firsts, ends)])


class CurveShape(PrimitiveCloud):
    """A curve shape: sets ``pos``, ``radius`` and ``firsts`` (:func:`control_points`) of
    curves of at least ``MIN_POINTS`` control points, for the shape ``NAME``, and its box;
    the subclass calls :meth:`build` with its segments' boxes."""
    NAME = ""
    MIN_POINTS = 2

    def __init__(self, props):
        refuse_unsupported(props, self.NAME)
        super().__init__(props)
        refuse_sampling(self, props, self.NAME)
        self.pos, self.radius, self.firsts = control_points(props, self.MIN_POINTS)
        r = self.radius[:, None]
        self.box = (np.min(self.pos - r, 0).astype(np.float64),
                    np.max(self.pos + r, 0).astype(np.float64))
        self.inv_area = 0.0

    def build(self, lo: np.ndarray, hi: np.ndarray) -> None:
        """The BVH over the segments' boxes [lo, hi] (S, 3)."""
        self.lo, self.hi = lo, hi
        self.bvh = BoxBVH(lo, hi)

    def bbox(self):
        """The control points' spheres' box, as Mitsuba's."""
        return self.box
