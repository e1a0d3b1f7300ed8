"""A tiny path tracer in numpy: diffuse rectangles and cubes lit by rectangular lights,
such as the Cornell box of ``scenes/cornell-box.xml``. It is the renderer under test of
``docs/validating-your-renderer.md``, written to be read and checked, not to be fast.

It estimates the radiance reaching the camera through each film sample with next-event
estimation (a light sample at every vertex) and no MIS: emission that a scattered ray
finds is not counted, only the emission the camera ray sees (pbrt-v4's
SimplePathIntegrator with light sampling: Pharr, Jakob and Humphreys, Physically Based
Rendering, 4th ed., sec. 13.3). Along a path x_1, x_2, ... from the camera,

    L = Le(x_1) + sum_k  T_k  f(x_k)  Le(y_k)  G(x_k, y_k) / p_A(y_k)             (1)
    G(x, y) = V(x, y) cos(theta_x) cos(theta_y) / |x - y|^2                        (2)
    T_1 = 1,   T_(k+1) = T_k  f(x_k) cos(theta_k) / p(w_k)                        (3)

with f = rho / pi (a diffuse BSDF, one-sided: black from behind, as Mitsuba's), y_k a
uniform point on a light chosen uniformly (p_A = 1 / (lights x its area)) and w_k drawn
from the cosine-weighted hemisphere (p = cos / pi, so that T_(k+1) = T_k rho). A path has
at most ``max_depth`` segments, the light sample's counted, as in Mitsuba's ``path``;
past ``rr_depth`` vertices it survives Russian roulette with probability
q = min(max T, 0.95), its throughput divided by q, which keeps (1) unbiased.

The film is Mitsuba's ``hdrfilm``: samples uniform in their pixel, and each pixel the
weighted mean of the samples its filter reaches,

    pixel = sum_s w(x_s) L_s / sum_s w(x_s)                                        (4)

with the ``box`` filter the plain mean of its own samples, with the ``gaussian`` (the
default: sigma 0.5, cut at 4 sigma and shifted to 0 there) a mean over 2 pixels around.

    python docs/examples/tiny_path_tracer.py --scene scenes/cornell-box.xml \\
        --seed 0 --spp 16 --out out.exr -D res=64 [--bug missing-cosine]

``--bug`` plants one of the common bugs of ``BUGS``, each at a line marked BUG.
"""
import argparse
import math
import re
import xml.etree.ElementTree as ET

import numpy as np

BUGS = {"missing-cosine": "the light sample's G without cos(theta_x)",
        "wrong-pdf": "cosine-weighted directions divided by the uniform pdf 1 / (2 pi)",
        "roulette": "Russian roulette's survivors not divided by q"}
EPS = 1e-4  # rays start this far along, so that a surface does not shadow itself


# --- The scene, read from the Mitsuba XML file ---------------------------------------

def numbers(text):
    return [float(x) for x in re.split(r"[,\s]+", text.strip())]


def unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def vector(el, default):
    """A <translate>/<scale>'s value="x, y, z" (or one number), else its x=, y=, z=."""
    if el.get("value") is not None:
        v = numbers(el.get("value"))
        return np.array(v * 3 if len(v) == 1 else v)
    return np.array([float(el.get(a, default)) for a in "xyz"])


def to_world(el):
    """The 4 x 4 matrix of ``el``'s <transform name="to_world">, each step applied after
    the ones before it, as Mitsuba composes them."""
    M = np.eye(4)
    for op in el.findall("transform[@name='to_world']/*"):
        A = np.eye(4)
        if op.tag == "translate":
            A[:3, 3] = vector(op, 0)
        elif op.tag == "scale":
            A[:3, :3] = np.diag(vector(op, 1))
        elif op.tag == "rotate":               # Rodrigues' formula, angle in degrees
            a = vector(op, 0) / np.linalg.norm(vector(op, 0))
            angle = math.radians(float(op.get("angle")))
            K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
            A[:3, :3] = np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K
        elif op.tag == "lookat":               # columns: left, up, forward, origin
            o, t, up = (np.array(numbers(op.get(k))) for k in ("origin", "target", "up"))
            fwd = unit(t - o)
            left = unit(np.cross(up, fwd))
            A[:3, :3] = np.stack([left, np.cross(fwd, left), fwd], axis=1)
            A[:3, 3] = o
        else:
            raise ValueError(f"transform <{op.tag}> is not supported")
        M = A @ M
    return M


def faces(shape_type):
    """The parallelograms (corner, edge 1, edge 2) of Mitsuba's unit shape, with
    cross(edge 1, edge 2) along its outward normal."""
    if shape_type == "rectangle":              # [-1, 1]^2 at z = 0, facing +z
        return [((-1, -1, 0), (2, 0, 0), (0, 2, 0))]
    if shape_type == "cube":                   # [-1, 1]^3
        out = []
        for a, b, c in np.eye(3)[[[0, 1, 2], [1, 2, 0], [2, 0, 1]]]:
            out += [(a - b - c, 2 * b, 2 * c), (-a - b - c, 2 * c, 2 * b)]
        return out
    raise ValueError(f"shape type {shape_type!r} is not supported")


class Scene:
    """Film, camera and integrator settings, and the faces as rows of the arrays P (a
    corner), E1, E2 (edges), N (unit normal), AREA, D1, D2 (dual edges), RHO
    (reflectance) and LE (emitted radiance)."""

    def __init__(self, path, params=None):
        root = ET.parse(path).getroot()
        values = {d.get("name"): d.get("value") for d in root.iter("default")}
        values.update(params or {})

        def get(el, name, default=None):    # a parameter's value, $names substituted
            v = next((c.get("value") for c in el if c.get("name") == name), default)
            return v if v is None else re.sub(r"\$(\w+)", lambda m: str(values[m[1]]),
                                            str(v))

        integrator, sensor = root.find("integrator"), root.find("sensor")
        film, rfilter = sensor.find("film"), sensor.find("film/rfilter")
        self.max_depth = int(get(integrator, "max_depth", -1))
        self.rr_depth = int(get(integrator, "rr_depth", 5))
        self.spp = int(get(sensor.find("sampler"), "sample_count", 4))
        self.size = W, H = int(get(film, "width", 768)), int(get(film, "height", 576))
        self.rfilter = "gaussian" if rfilter is None else rfilter.get("type")
        if (self.rfilter not in FILTERS or (rfilter is not None and len(rfilter))
                or get(film, "sample_border") == "true"):
            raise ValueError("only the box and gaussian filters, as they come, and no "
                             "sample_border")
        M = to_world(sensor)
        self.origin, self.left, self.up, self.fwd = M[:3, 3], M[:3, 0], M[:3, 1], M[:3, 2]
        axis = get(sensor, "fov_axis", "x")
        axis = {"smaller": "xy"[W > H], "larger": "xy"[W < H]}.get(axis, axis)
        tan = math.tan(math.radians(float(get(sensor, "fov"))) / 2)
        self.tan = (tan, tan * H / W) if axis == "x" else (tan * W / H, tan)

        bsdfs = {b.get("id"): b for b in root.findall("bsdf")}
        rows = []
        for shape in root.findall("shape"):
            ref, emitter = shape.find("ref"), shape.find("emitter")
            bsdf = bsdfs[ref.get("id")] if ref is not None else shape.find("bsdf")
            if bsdf is not None and bsdf.get("type") != "diffuse":
                raise ValueError(f"bsdf {bsdf.get('type')!r} is not supported")
            rho = numbers(get(bsdf, "reflectance", "0.5")) if bsdf is not None else [0.5]
            le = numbers(get(emitter, "radiance")) if emitter is not None else [0.0]
            M = to_world(shape)
            R = M[:3, :3]
            rows += [(R @ p + M[:3, 3], R @ e1, R @ e2, rho * (3 // len(rho)),
                      le * (3 // len(le))) for p, e1, e2 in faces(shape.get("type"))]
        self.P, self.E1, self.E2, self.RHO, self.LE = (np.array(c, float)
                                                       for c in zip(*rows))
        n = np.cross(self.E1, self.E2)
        self.AREA = np.linalg.norm(n, axis=1)
        self.N = n / self.AREA[:, None]
        # Dual edges: a point P + u E1 + v E2 has u = (x - P) . D1 and v = (x - P) . D2.
        c1, c2 = np.cross(self.E2, self.N), np.cross(self.N, self.E1)
        self.D1 = c1 / np.sum(self.E1 * c1, axis=1)[:, None]
        self.D2 = c2 / np.sum(self.E2 * c2, axis=1)[:, None]
        self.lights = np.flatnonzero(self.LE.max(axis=1) > 0)

    def intersect(self, o, d, t_max=np.inf):
        """The nearest face along each ray o + t d, t in (EPS, t_max): (t, face), face -1
        where there is none. Every ray against every face: (rays, faces) arrays."""
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (np.sum(self.P * self.N, axis=1) - o @ self.N.T) / (d @ self.N.T)
        u = o @ self.D1.T - np.sum(self.P * self.D1, axis=1) + t * (d @ self.D1.T)
        v = o @ self.D2.T - np.sum(self.P * self.D2, axis=1) + t * (d @ self.D2.T)
        hit = (t > EPS) & (t < np.reshape(t_max, (-1, 1)))
        t = np.where(hit & (u >= 0) & (u <= 1) & (v >= 0) & (v <= 1), t, np.inf)
        face = np.argmin(t, axis=1)
        t = t[np.arange(len(t)), face]
        return t, np.where(t < np.inf, face, -1)

    def camera_rays(self, pos):
        """Mitsuba's perspective camera: rays through image positions ``pos`` (pixels,
        x right, y down)."""
        x = (1 - 2 * pos[:, :1] / self.size[0]) * self.tan[0]    # along left
        y = (1 - 2 * pos[:, 1:] / self.size[1]) * self.tan[1]    # along up
        d = unit(self.fwd + x * self.left + y * self.up)
        return np.broadcast_to(self.origin, d.shape), d


# --- The estimator, eq. (1) to (3) ----------------------------------------------------

def dot(a, b):
    return np.sum(a * b, axis=1)


def cosine_hemisphere(n, u):
    """Directions about unit normals n with pdf cos(theta) / pi: the normal plus a
    uniform point on the unit sphere, normalised (Shirley, Ray Tracing in One Weekend,
    "True Lambertian Reflection")."""
    z, phi = 1 - 2 * u[:, 0], 2 * np.pi * u[:, 1]
    r = np.sqrt(1 - z * z)
    return unit(n + np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1))


def radiance(scene, o, d, rng, bug=None):
    """Eq. (1) for each camera ray (o, d): (rays, 3)."""
    L, T = np.zeros(d.shape), np.ones(d.shape)
    path = np.arange(len(d))                      # the live paths, as rows of L
    t, f = scene.intersect(o, d)
    front = (f >= 0) & (dot(d, scene.N[f]) < 0)   # one-sided: nothing from behind
    L[front] += scene.LE[f[front]]                # Le(x_1): the camera sees a light
    k = 1                                         # segments so far
    while len(path) and (scene.max_depth < 0 or k < scene.max_depth):
        path, o, d, t, f, T = (a[front] for a in (path, o, d, t, f, T))
        x, n, rho = o + t[:, None] * d, scene.N[f], scene.RHO[f]
        # Next-event estimation: a uniform point y on a light chosen uniformly.
        light = scene.lights[rng.integers(len(scene.lights), size=len(path))]
        u = rng.random((len(path), 2))
        y = scene.P[light] + u[:, :1] * scene.E1[light] + u[:, 1:] * scene.E2[light]
        dist = np.linalg.norm(y - x, axis=1)
        w = (y - x) / dist[:, None]
        cos_x, cos_y = dot(n, w), -dot(scene.N[light], w)
        ok = (cos_x > 0) & (cos_y > 0)
        ok[ok] = scene.intersect(x[ok], w[ok], dist[ok] - EPS)[1] < 0    # V(x, y)
        G = np.where(ok, cos_x * cos_y, 0) / dist ** 2                    # eq. (2)
        if bug == "missing-cosine":
            G = np.where(ok, cos_y, 0) / dist ** 2                        # BUG
        p_A = 1 / (len(scene.lights) * scene.AREA[light])
        L[path] += T * rho / np.pi * scene.LE[light] * (G / p_A)[:, None]
        if scene.max_depth >= 0 and k + 1 >= scene.max_depth:
            break                    # the next light sample would be one segment too many
        # The next direction, cosine-weighted: eq. (3).
        d = cosine_hemisphere(n, rng.random((len(path), 2)))
        pdf = dot(n, d) / np.pi
        if bug == "wrong-pdf":
            pdf = np.full(len(path), 1 / (2 * np.pi))                     # BUG
        T = T * rho / np.pi * (dot(n, d) / pdf)[:, None]
        k += 1
        if k > scene.rr_depth:       # Russian roulette past rr_depth vertices
            q = np.minimum(T.max(axis=1), 0.95)
            T = T / q[:, None]
            if bug == "roulette":
                T = T * q[:, None]                                        # BUG
            survive = rng.random(len(path)) < q
            path, x, n, d, T = (a[survive] for a in (path, x, n, d, T))
        o = x
        t, f = scene.intersect(o, d)
        front = (f >= 0) & (dot(d, scene.N[f]) < 0)
    return L


# --- The film, eq. (4) ----------------------------------------------------------------

FILTERS = {  # weight(x) and radius, as Mitsuba's box and gaussian (stddev 0.5)
    "box": (lambda x: (np.abs(x) < 0.5) * 1.0, 0.5),
    "gaussian": (lambda x: np.maximum(0, np.exp(-2 * x * x) - math.exp(-8)), 2.0)}


def render(scene, spp, seed, bug=None):
    """One image (H, W, 3) of ``spp`` samples a pixel, its random numbers from ``seed``."""
    rng = np.random.default_rng(seed)
    W, H = scene.size
    pixel = np.repeat(np.arange(W * H), spp)
    pos = np.stack([pixel % W, pixel // W], axis=1) + rng.random((len(pixel), 2))
    L = radiance(scene, *scene.camera_rays(pos), rng, bug)
    weight, radius = FILTERS[scene.rfilter]
    sums = np.zeros((4, W * H))                  # sum w L (3 channels) and sum w
    # A sample at x in pixel q reaches each pixel p with |p + 0.5 - x| <= radius.
    reach = range(math.ceil(-0.5 - radius), math.ceil(0.5 + radius))
    for dy in reach:
        for dx in reach:
            px, py = pixel % W + dx, pixel // W + dy
            inside = (px >= 0) & (px < W) & (py >= 0) & (py < H)
            w = weight(px + 0.5 - pos[:, 0]) * weight(py + 0.5 - pos[:, 1]) * inside
            for c, value in enumerate((*(L.T * w), w)):
                sums[c] += np.bincount(np.where(inside, py * W + px, 0), value, W * H)
    return (sums[:3] / sums[3]).T.reshape(H, W, 3)


def write_exr(path, image):
    """An OpenEXR file of float32 channels R, G, B."""
    import OpenEXR
    channels = {c: np.ascontiguousarray(image[..., i], np.float32)
                for i, c in enumerate("RGB")}
    header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
    with OpenEXR.File(header, channels) as f:
        f.write(path)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scene", default="scenes/cornell-box.xml")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--spp", type=int, default=None, help="default: the scene's")
    ap.add_argument("--out", default="tiny.exr")
    ap.add_argument("-D", dest="params", action="append", default=[],
                    metavar="NAME=VALUE", help="set a <default> of the scene, as mitsuba -D")
    ap.add_argument("--bug", choices=sorted(BUGS), help="plant one of the bugs")
    args = ap.parse_args(argv)
    scene = Scene(args.scene, dict(p.split("=", 1) for p in args.params))
    write_exr(args.out, render(scene, args.spp or scene.spp, args.seed, args.bug))


if __name__ == "__main__":
    main()
