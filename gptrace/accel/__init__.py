"""Ray-triangle intersection: a BVH (``bvh``) for meshes, and for a handful of
triangles a kernel with their data compiled in (``unrolled``)."""
from .bvh import BVH
from .triangle import intersect_triangle
from .unrolled import MAX_TRIANGLES, UnrolledTriangles

__all__ = ["BVH", "MAX_TRIANGLES", "UnrolledTriangles", "intersect_triangle"]
