"""The reference ray tracer: the lecture's program skeleton (page 104) in float64 numpy.

    0. We have a list of all objects                         -> scene.objects
    1. For each pixel                                         -> render_cpu (all pixels at once)
       1. compute the corresponding point in the world        -> camera.primary_rays
       2. compute the ray from the eye to that point
       3. compute colour(ray, depth)                          -> CpuTracer.color(rays, 0)

    colour(ray, depth):
    1. intersect the ray with the surfaces; hits behind its origin are of no interest
    2. no interesting hit: return the background colour
    3. else let P be the nearest hit
       1. light = emission + ambient (we compute it ourselves; OpenGL no longer helps)
       2. for every point light: if it is visible, add its diffuse and specular parts
       3. if P reflects enough and the depth is low enough: add colour(reflected ray, depth + 1)
       4. return the light

The one difference from the page: `color` takes a whole batch of rays — every ray still alive at
that depth — so numpy does the arithmetic; the recursion is the lecture's. Page 103's refraction
and page 102's "emitting material ends the ray" are added the same way. docs/raytrace.md defines
the semantics; shaders/raytrace.glsl computes the same thing on the GPU.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.raytrace.camera import primary_rays
from app.raytrace.progress import Progress
from app.raytrace.scene_file import Plane, SceneDescription
from app.raytrace.shapes import HIT, NORMAL, checker_parity, dot
from app.raytrace.stats import TraceStats

ROWS_PER_CHUNK = 32  # the progress bar advances per band of rows; each band is one numpy batch


@dataclass
class Rays:
    origin: np.ndarray  # (n, 3)
    direction: np.ndarray  # (n, 3), unit length
    weight: np.ndarray  # (n,): the product of k_r / k_t along the path, for the min_weight test
    pixel: np.ndarray  # (n,): flat pixel index, for the statistics

    def take(self, index: np.ndarray) -> Rays:
        return Rays(self.origin[index], self.direction[index], self.weight[index], self.pixel[index])


def reflect(d: np.ndarray, n: np.ndarray) -> np.ndarray:
    """The main reflection direction of d about the unit normal n."""
    return d - 2.0 * dot(d, n)[:, None] * n


def refract(d: np.ndarray, n: np.ndarray, eta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Snell's law for unit d against the normal n facing it, eta = n_from / n_to.

    Returns the transmitted directions and a mask of total internal reflection (no real solution:
    sin θ_t = eta sin θ_i > 1, i.e. past the critical angle asin(1 / eta))."""
    cos_i = -dot(d, n)
    k = 1.0 - eta * eta * (1.0 - cos_i * cos_i)
    tir = k < 0.0
    t = eta[:, None] * d + (eta * cos_i - np.sqrt(np.maximum(k, 0.0)))[:, None] * n
    return t, tir


class CpuTracer:
    def __init__(self, scene: SceneDescription, stats: TraceStats) -> None:
        self.scene = scene
        self.stats = stats
        self.eps = scene.render.epsilon
        names = list(scene.materials)
        index = {name: i for i, name in enumerate(names)}
        mats = [scene.materials[name] for name in names]

        def column(attr):
            return np.array([getattr(m, attr) for m in mats], dtype=np.float64)

        self.ambient, self.diffuse, self.specular = column("ambient"), column("diffuse"), column("specular")
        self.emission, self.shininess = column("emission"), column("shininess")
        self.k_reflect, self.k_transmit, self.ior = column("reflect"), column("transmit"), column("ior")
        self.is_light = np.array([m.light for m in mats], dtype=bool)
        self.object_material = np.array([index[o.material] for o in scene.objects], dtype=np.int64)

    # 1. hits -----------------------------------------------------------------------------
    def nearest(self, o: np.ndarray, d: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The nearest t > ε over all objects, and which object (-1: none)."""
        t = np.full(len(o), np.inf)
        which = np.full(len(o), -1, dtype=np.int64)
        for k, obj in enumerate(self.scene.objects):
            tk = HIT[type(obj)](obj, o, d, self.eps)
            closer = tk < t
            t[closer] = tk[closer]
            which[closer] = k
        return t, which

    def blocked(self, o: np.ndarray, d: np.ndarray, distance: np.ndarray) -> np.ndarray:
        """Shadow test: does any object lie between ε and the light? (Any object blocks.)"""
        hit = np.zeros(len(o), dtype=bool)
        for obj in self.scene.objects:
            hit |= HIT[type(obj)](obj, o, d, self.eps) < distance
        return hit

    def surface(self, which: np.ndarray, p: np.ndarray, d: np.ndarray):
        """Normals flipped toward the ray (two-sided), whether the ray enters, and the material."""
        n = np.empty_like(p)
        material = self.object_material[which].copy()
        for k, obj in enumerate(self.scene.objects):
            sel = which == k
            if sel.any():
                n[sel] = NORMAL[type(obj)](obj, p[sel])
                if isinstance(obj, Plane) and obj.checker:
                    odd = checker_parity(obj, p[sel])
                    material[np.nonzero(sel)[0][odd]] = list(self.scene.materials).index(obj.checker)
        entering = dot(d, n) < 0.0
        return np.where(entering[:, None], n, -n), entering, material

    # colour(ray, depth) --------------------------------------------------------------------
    def color(self, rays: Rays, depth: int) -> np.ndarray:
        render = self.scene.render
        self.stats.add_depth(rays.pixel, depth)
        result = np.zeros((len(rays.pixel), 3))

        # 1. the rays' hits; those behind the origin (t <= ε) were never counted.
        t, which = self.nearest(rays.origin, rays.direction)

        # 2. no interesting hit: the background.
        miss = which < 0
        result[miss] = render.background
        self.stats.add("background", rays.pixel[miss])
        index = np.nonzero(~miss)[0]
        if len(index) == 0:
            return result

        # 3. P is the nearest hit.
        r = rays.take(index)
        p = r.origin + t[index, None] * r.direction
        n, entering, m = self.surface(which[index], p, r.direction)

        # An emitting material marked as a light source (an extended light source) ends the ray.
        lamp = self.is_light[m]
        result[index[lamp]] = self.emission[m[lamp]]
        self.stats.add("emission", r.pixel[lamp])
        keep = np.nonzero(~lamp)[0]
        index, r, p, n, entering, m = index[keep], r.take(keep), p[keep], n[keep], entering[keep], m[keep]

        # 3.1 light = emission + ambient.
        light = self.emission[m] + self.ambient[m] * np.asarray(render.ambient)

        # 3.2 every point light that P sees adds its diffuse and specular parts.
        for source in self.scene.lights:
            light += self.direct_light(source, p, n, -r.direction, m, r.pixel)

        # 3.3 reflective enough and not too deep: add colour(reflected ray, depth + 1); page 103's
        # refraction likewise. Total internal reflection hands the transmitted share to reflection.
        k_r, k_t = self.k_reflect[m].copy(), self.k_transmit[m].copy()
        eta = np.where(entering, 1.0 / self.ior[m], self.ior[m])
        t_dir, tir = refract(r.direction, n, eta)
        deeper = np.full(len(m), depth < render.max_depth)
        tir &= k_t > 0.0
        self.stats.add(
            "tir", r.pixel[tir & deeper & (k_t * r.weight >= render.min_weight)]
        )  # a refraction was due
        k_r = np.where(tir, k_r + k_t, k_r)
        k_t = np.where(tir, 0.0, k_t)
        # "Reflective enough": k > 0 and k·weight >= min_weight (so min_weight 0 still stops at k = 0).
        want_reflect = (k_r > 0.0) & (k_r * r.weight >= render.min_weight)
        want_refract = (k_t > 0.0) & (k_t * r.weight >= render.min_weight)
        go_reflect = deeper & want_reflect
        go_refract = deeper & want_refract

        if go_reflect.any():
            sel = np.nonzero(go_reflect)[0]
            child = Rays(
                p[sel] + self.eps * n[sel],
                reflect(r.direction[sel], n[sel]),
                r.weight[sel] * k_r[sel],
                r.pixel[sel],
            )
            self.stats.add("reflected", child.pixel)
            light[sel] += k_r[sel, None] * self.color(child, depth + 1)
        if go_refract.any():
            sel = np.nonzero(go_refract)[0]
            child = Rays(p[sel] - self.eps * n[sel], t_dir[sel], r.weight[sel] * k_t[sel], r.pixel[sel])
            self.stats.add("refracted", child.pixel)
            light[sel] += k_t[sel, None] * self.color(child, depth + 1)

        # Paths that go no further end by depth (they would have gone on) or by weight.
        ended = ~(go_reflect | go_refract)
        wanted = want_reflect | want_refract
        self.stats.add("depth", r.pixel[ended & wanted])
        self.stats.add("weight", r.pixel[ended & ~wanted])

        # 3.4 return the light.
        result[index] = light
        return result

    def direct_light(self, source, p, n, v, m, pixel) -> np.ndarray:
        """att · I_e · (k_d (N·L) + k_s (R·V)^n) for the points that see the light, else 0.

        A light behind the surface (N·L <= 0) adds nothing and needs no shadow ray, as in GL."""
        render = self.scene.render
        to_light = np.asarray(source.position) - p
        distance = np.linalg.norm(to_light, axis=1)
        l_dir = to_light / distance[:, None]
        n_dot_l = dot(n, l_dir)
        facing = np.nonzero(n_dot_l > 0.0)[0]
        origin = p[facing] + self.eps * n[facing]
        reach = np.linalg.norm(np.asarray(source.position) - origin, axis=1)
        self.stats.add("shadow", pixel[facing])
        visible = facing[~self.blocked(origin, l_dir[facing], reach)]

        nn, ll, vv, mm = n[visible], l_dir[visible], v[visible], m[visible]
        if render.specular == "reflect":
            r_dir = 2.0 * n_dot_l[visible, None] * nn - ll
            cos_s = np.maximum(dot(r_dir, vv), 0.0)
        else:
            half = ll + vv
            cos_s = np.maximum(dot(nn, half / np.linalg.norm(half, axis=1, keepdims=True)), 0.0)
        spec = np.power(cos_s, self.shininess[mm])  # 0^0 = 1: shininess 0 is a flat highlight, as GL
        a, b, c = source.attenuation
        dist = distance[visible]
        att = 1.0 / (a + b * dist + c * dist * dist)
        term = self.diffuse[mm] * n_dot_l[visible, None] + self.specular[mm] * spec[:, None]
        out = np.zeros_like(p)
        out[visible] = att[:, None] * np.asarray(source.color) * term
        return out


def render_cpu(
    scene: SceneDescription, progress: bool = True, stats: bool = True
) -> tuple[np.ndarray, TraceStats | None]:
    """Trace every pixel; returns linear colours (h, w, 3) float64 clamped to [0, 1] and statistics
    (None with `stats=False`, which a large picture wants: they take 208 bytes a pixel)."""
    width, height = scene.camera.size
    image = np.zeros((height * width, 3))
    counted = TraceStats(width, height) if stats else None
    for pixels, colours in trace_bands(scene, progress, counted):
        image[pixels] = colours
    return np.clip(image.reshape(height, width, 3), 0.0, 1.0), counted


def trace_bands(scene: SceneDescription, progress: bool = True, stats: TraceStats | None = None):
    """Yields (flat pixel indices, linear colours) a band of rows at a time, counting into `stats`
    when given; the primary rays are made per band, so memory grows with the width, not with the
    picture."""
    width, height = scene.camera.size
    counted = stats if stats is not None else NoStats()
    tracer = CpuTracer(scene, counted)
    bar = Progress(height, "cpu ray tracing") if progress else None
    for row in range(0, height, ROWS_PER_CHUNK):
        rows = range(row, min(row + ROWS_PER_CHUNK, height))
        pixels = np.arange(rows.start * width, rows.stop * width)
        origin, direction = primary_rays(scene.camera, rows)
        counted.add("primary", pixels)
        colours = tracer.color(Rays(origin, direction, np.ones(len(pixels)), pixels), 0)
        if bar:
            bar.update(rows.stop)
        yield pixels, colours
    if bar:
        bar.close()


class NoStats:
    """The statistics interface, counting nothing."""

    def add(self, name: str, pixels, amount=1) -> None:
        pass

    def add_depth(self, pixels, depth: int) -> None:
        pass


def to_uint8(image: np.ndarray) -> np.ndarray:
    """Linear [0, 1] colours to 8 bits, rounding to nearest: the one conversion both tracers use."""
    return np.floor(np.clip(image, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)
