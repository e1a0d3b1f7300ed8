"""Mitsuba 3.9.1: a vertex attribute of a shapegroup's mesh, read at a hit on an
instance that is not placed by the identity, is interpolated at the wrong point.

A unit square in z = 0 (two triangles) whose corners carry the attribute
``vertex_color`` = (x, y, 0) of their group-space position, so the exact value at any
point of the square is that point's (x, y, 0) in group space. The square is placed by
an instance (turned 90 degrees about z, moved by (3, 0, 0)), and, as a control, by the
same transform on a plain mesh outside a group. Rays from above at known points;
``eval_attribute`` at each hit (what the ``mesh_attribute`` texture returns).

    python scenes/findings/instance-vertex-attributes.py
"""
try:  # gptrace, where installed, points Dr.Jit at a working libLLVM
    import gptrace  # noqa: F401
except ImportError:
    pass
import mitsuba as mi
import numpy as np

mi.set_variant("llvm_ad_rgb")
CORNERS = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], np.float32)
PLACE = mi.ScalarTransform4f().translate([3, 0, 0]) @ mi.ScalarTransform4f().rotate([0, 0, 1], 90)


def square(to_world=None):
    mesh = mi.Mesh("square", vertex_count=4, face_count=2)
    params = mi.traverse(mesh)
    corners = CORNERS if to_world is None else np.array([to_world @ mi.ScalarPoint3f(*c) for c in CORNERS])
    params["vertex_positions"] = mi.Float(np.ravel(corners).astype(np.float32))
    params["faces"] = mi.UInt32([0, 1, 2, 0, 2, 3])
    params.update()
    mesh.add_attribute("vertex_color", 3, mi.Float(np.ravel(CORNERS)))   # group-space (x, y, 0)
    return mesh


scenes = {
    "instance": mi.load_dict({"type": "scene",
                              "group": {"type": "shapegroup", "square": square()},
                              "placed": {"type": "instance", "shapegroup": {"type": "ref", "id": "group"},
                                         "to_world": PLACE}}),
    "plain mesh": mi.load_dict({"type": "scene", "square": square(PLACE)}),
}
local = np.array([[0.25, 0.5, 0], [0.75, 0.25, 0], [0.5, 0.9, 0]], np.float32)   # group space
world = np.array([PLACE @ mi.ScalarPoint3f(*p) for p in local])
rays = mi.Ray3f(mi.Point3f(*(world + [0, 0, 1]).T.astype(np.float32)), mi.Vector3f(0, 0, -1))
print(f"Mitsuba {mi.__version__}, {mi.variant()}; exact values: the points' group-space (x, y, 0)")
for name, scene in scenes.items():
    si = scene.ray_intersect(rays)
    value = np.asarray(si.shape.eval_attribute_3("vertex_color", si)).T
    for p, v in zip(local, value):
        print(f"{name:10s} hit at group-space {p[:2]}: vertex_color {np.round(v, 4)}, exact {p}")
