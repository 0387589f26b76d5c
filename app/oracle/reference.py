"""The analytic reference renderer: exact spheres, tori and planes, ray-cast and lit per pixel in float64.

This is the ground truth that flat, Gouraud and Phong shading approximate. It uses the same camera
as a GL scene — a modelview and a projection matrix (numpy (4, 4) float64 in math convention: column
vectors, M[row, col]) and a viewport — and GL's conventions throughout:

- a ray per pixel through its centre (x + 0.5, y + 0.5 in window coordinates), from the near plane
  (NDC z = −1) to the far plane (NDC z = +1), so t ∈ [0, 1] is exactly GL's near/far clipping;
- the exact surface point and normal in eye space, the normal transformed by the inverse transpose
  of the modelview (what GL_NORMALIZE gives for a tessellated version of the shape);
- lighting per pixel with `app.oracle.lighting_model` (lights already in eye space), one-sided unless the
  light model is two-sided, where a back-facing hit uses the back material and the negated normal;
- colours quantised as GL does (round to the nearest of 255 levels), the clear colour behind;
- the image as `gl.read_image()` returns it: (h, w, 4) uint8, row 0 at the top.

Shapes live in object coordinates with an optional object→model `transform`, so a scene's own
glTranslate/glRotate/glScale chain can be reproduced: eye = modelview @ transform @ object.
Rays are intersected in object space (the inverse transform keeps the ray parameter t), which makes
non-uniform scales exact too.

Torus intersection (a quartic): solving it per pixel with numpy.roots is far too slow, and the
closed-form quartic is ill-conditioned at grazing rays. Instead the exact signed distance of a torus,
|(√(x²+y²) − R, z)| − r, is sphere-traced along each ray from where it enters the bounding sphere of
radius R + r: each step advances by the distance to the surface, so it can never step over the first
hit, and all rays march together as numpy arrays (the set of active rays shrinks as they finish).
A ray is a hit once it is within `1e-9 (R + r)` of the surface; then safeguarded Newton steps on the
distance (derivative n·d) polish t to float64 precision: a step is kept only if it brings the point
closer to the surface and moves it less than 1e-3 (R + r), so it cannot jump to another root.
Rays that pass closer than that tolerance count as hits: the silhouette is exact to ~1e-9 of the
torus's size. A marching cap (`TORUS_MAX_STEPS`) bounds the work on near-grazing rays; a ray still
marching then is a miss and counted in `Rendering.unresolved`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from app.oracle.lighting_model import LightModel, evaluate, gl_default_material, quantize

TORUS_TOLERANCE = 1e-9  # relative to R + r
TORUS_MAX_STEPS = 4000


@dataclass(frozen=True)
class Sphere:
    """A sphere in object coordinates; outward normals are its front."""

    center: tuple = (0.0, 0.0, 0.0)
    radius: float = 1.0
    material: object = None  # None: GL's default material
    back_material: object = None  # two-sided lighting's back material; None: the front one
    transform: object = None  # (4, 4) object → model; None: identity


@dataclass(frozen=True)
class Torus:
    """glutSolidTorus's torus: around the object z axis, in the xy-plane, centred at the origin."""

    inner_radius: float = 0.25  # the tube's radius r (glutSolidTorus's innerRadius)
    outer_radius: float = 1.0  # from the centre to the tube's centre R (glutSolidTorus's outerRadius)
    material: object = None
    back_material: object = None
    transform: object = None


@dataclass(frozen=True)
class Plane:
    """The plane z = 0 of object space, normal +z; `half_size` (hx, hy) makes it a rectangle."""

    half_size: tuple | None = None
    material: object = None
    back_material: object = None
    transform: object = None


@dataclass
class Rendering:
    """What `render` returns: the image and, per pixel, what was hit (NaN / −1 where nothing)."""

    image: np.ndarray  # (h, w, 4) uint8, row 0 at the top
    mask: np.ndarray  # (h, w) bool: some shape covers the pixel
    color: np.ndarray  # (h, w, 4) float64 lit colour before quantisation (clear colour elsewhere)
    points: np.ndarray  # (h, w, 3) eye-space hit points
    normals: np.ndarray  # (h, w, 3) eye-space unit normals as lit (negated on two-sided back faces)
    shape_index: np.ndarray  # (h, w) int: which shape, −1 for none
    back_facing: np.ndarray  # (h, w) bool
    unresolved: int = 0  # torus rays that hit the marching cap (counted as misses)
    extra: dict = field(default_factory=dict)


def pixel_rays(projection, viewport, size):
    """Eye-space rays through the centres of the framebuffer pixels inside the viewport.

    Returns (rows, cols, origin, direction): image row/column of each ray (row 0 at the top), the
    ray's point on the near plane and its direction to the far plane (t = 1 is on the far plane).
    """
    width, height = size
    vx, vy, vw, vh = (int(v) for v in viewport)
    x_range = np.arange(max(vx, 0), min(vx + vw, width))
    y_range = np.arange(max(vy, 0), min(vy + vh, height))
    window_x, window_y = np.meshgrid(x_range + 0.5, y_range + 0.5)
    window_x, window_y = window_x.ravel(), window_y.ravel()
    ndc_x = 2.0 * (window_x - vx) / vw - 1.0
    ndc_y = 2.0 * (window_y - vy) / vh - 1.0
    inverse = np.linalg.inv(np.asarray(projection, dtype=np.float64))
    ends = []
    for ndc_z in (-1.0, 1.0):
        clip = np.column_stack([ndc_x, ndc_y, np.full_like(ndc_x, ndc_z), np.ones_like(ndc_x)])
        eye = clip @ inverse.T
        ends.append(eye[:, :3] / eye[:, 3:4])
    rows = (height - 1 - (window_y - 0.5)).astype(int)
    cols = (window_x - 0.5).astype(int)
    return rows, cols, ends[0], ends[1] - ends[0]


def _first_root_in_unit_interval(roots: list[np.ndarray]) -> np.ndarray:
    """The smallest of the candidate t arrays that lies in [0, 1]; inf where none does."""
    best = np.full(roots[0].shape, np.inf)
    for t in roots:
        valid = np.isfinite(t) & (t >= 0.0) & (t <= 1.0)
        best = np.where(valid & (t < best), t, best)
    return best


def _sphere_hits(shape: Sphere, origin, direction):
    """Smallest t in [0, 1] and object-space outward normals (the quadratic, solved stably)."""
    center = np.asarray(shape.center, dtype=np.float64)
    offset = origin - center
    a = np.einsum("ij,ij->i", direction, direction)
    b = 2.0 * np.einsum("ij,ij->i", offset, direction)
    c = np.einsum("ij,ij->i", offset, offset) - shape.radius**2
    disc = b * b - 4.0 * a * c
    root = np.sqrt(np.maximum(disc, 0.0))
    q = -0.5 * (b + np.where(b >= 0, root, -root))
    with np.errstate(divide="ignore", invalid="ignore"):
        t1, t2 = q / a, c / q
    hit = disc >= 0
    t = _first_root_in_unit_interval([np.where(hit, t1, np.inf), np.where(hit, t2, np.inf)])
    normals = (origin + np.where(np.isfinite(t), t, 0.0)[:, None] * direction - center) / shape.radius
    return t, normals, 0


def _plane_hits(shape: Plane, origin, direction):
    with np.errstate(divide="ignore", invalid="ignore"):
        t = -origin[:, 2] / direction[:, 2]
    t = np.where(np.isfinite(t), t, np.inf)
    if shape.half_size is not None:
        point = origin + np.where(np.isfinite(t), t, 0.0)[:, None] * direction
        hx, hy = shape.half_size
        t = np.where((np.abs(point[:, 0]) <= hx) & (np.abs(point[:, 1]) <= hy), t, np.inf)
    t = _first_root_in_unit_interval([t])
    normals = np.broadcast_to(np.array([0.0, 0.0, 1.0]), origin.shape)
    return t, normals, 0


def torus_distance(points, major: float, minor: float) -> np.ndarray:
    """Signed distance from object-space points to the torus (negative inside the tube)."""
    ring = np.hypot(points[:, 0], points[:, 1]) - major
    return np.hypot(ring, points[:, 2]) - minor


def torus_normal(points, major: float) -> np.ndarray:
    """Outward unit normal: from the nearest point of the tube's centre circle to the point."""
    rho = np.hypot(points[:, 0], points[:, 1])
    scale = np.divide(major, rho, out=np.zeros_like(rho), where=rho > 0)
    axis_point = np.column_stack([points[:, 0] * scale, points[:, 1] * scale, np.zeros_like(rho)])
    offset = points - axis_point
    return offset / np.linalg.norm(offset, axis=1, keepdims=True)


def _torus_hits(shape: Torus, origin, direction):
    """First hit by sphere tracing the exact distance, then bounded Newton (module docstring)."""
    major, minor = float(shape.outer_radius), float(shape.inner_radius)
    bound = Sphere(radius=major + minor)
    n = len(origin)
    speed = np.linalg.norm(direction, axis=1)  # object-space length per unit t
    # Enter the bounding sphere (or start at t = 0 inside it); leave at its exit or the far plane.
    a = speed**2
    b = 2.0 * np.einsum("ij,ij->i", origin, direction)
    c = np.einsum("ij,ij->i", origin, origin) - bound.radius**2
    disc = b * b - 4.0 * a * c
    root = np.sqrt(np.maximum(disc, 0.0))
    enter = np.maximum((-b - root) / (2 * a), 0.0)
    leave = np.minimum((-b + root) / (2 * a), 1.0)
    candidates = np.nonzero((disc >= 0) & (enter <= leave))[0]

    tolerance = TORUS_TOLERANCE * (major + minor)
    bracket = 1e-3 * (major + minor)  # how far (object units) Newton may move a sphere-traced hit
    t_hit = np.full(n, np.inf)
    t = enter[candidates]
    active = candidates
    limit = leave[candidates]
    steps = 0
    while len(active) and steps < TORUS_MAX_STEPS:
        # |distance| so that a ray starting inside the tube (near plane cutting it) finds its exit.
        distance = np.abs(torus_distance(origin[active] + t[:, None] * direction[active], major, minor))
        done = distance < tolerance
        t_hit[active[done]] = t[done]
        t = t + distance / speed[active]
        keep = ~done & (t <= limit)
        active, t, limit = active[keep], t[keep], limit[keep]
        steps += 1
    unresolved = len(active)

    hit = np.nonzero(np.isfinite(t_hit))[0]
    t = t_hit[hit]
    o_hit, d_hit = origin[hit], direction[hit]
    value = torus_distance(o_hit + t[:, None] * d_hit, major, minor)
    for _ in range(6):
        point = o_hit + t[:, None] * d_hit
        slope = np.einsum("ij,ij->i", torus_normal(point, major), d_hit)
        with np.errstate(divide="ignore", invalid="ignore"):
            candidate = t - np.where(np.abs(slope) > 0, value / slope, 0.0)
        candidate = np.where(np.isfinite(candidate), candidate, t)
        candidate_value = torus_distance(o_hit + candidate[:, None] * d_hit, major, minor)
        # Safeguard: keep a Newton step only if it brings the point closer to the surface and stays
        # within the bracket; a grazing ray (slope ≈ 0) keeps its sphere-traced t (within tolerance).
        better = (np.abs(candidate_value) < np.abs(value)) & (
            np.abs(candidate - t_hit[hit]) * speed[hit] <= bracket
        )
        t = np.where(better, candidate, t)
        value = np.where(better, candidate_value, value)
    t_hit[hit] = np.clip(t, 0.0, 1.0)
    points = origin + np.where(np.isfinite(t_hit), t_hit, 0.0)[:, None] * direction
    return t_hit, torus_normal(points, major), unresolved


_INTERSECT = {Sphere: _sphere_hits, Torus: _torus_hits, Plane: _plane_hits}


def render(
    shapes,
    modelview,
    projection,
    viewport,
    lights,
    light_model: LightModel | None = None,
    clear_color=(0.0, 0.0, 0.0, 0.0),
    size=None,
) -> Rendering:
    """Ray-cast `shapes` through the GL camera and light each hit with the GL lighting equation.

    `lights` are in eye space (Light or dict, see app.oracle.lighting_model); `size` is the framebuffer
    (w, h), by default just large enough for the viewport. Returns a `Rendering`.
    """
    light_model = light_model or LightModel()
    modelview = np.asarray(modelview, dtype=np.float64)
    vx, vy, vw, vh = (int(v) for v in viewport)
    width, height = size if size is not None else (vx + vw, vy + vh)
    rows, cols, origin, direction = pixel_rays(projection, viewport, (width, height))

    count = len(origin)
    best_t = np.full(count, np.inf)
    best_shape = np.full(count, -1)
    eye_normals = np.zeros((count, 3))
    unresolved = 0
    for index, shape in enumerate(shapes):
        transform = np.eye(4) if shape.transform is None else np.asarray(shape.transform, dtype=np.float64)
        to_eye = modelview @ transform
        to_object = np.linalg.inv(to_eye)
        object_origin = origin @ to_object[:3, :3].T + to_object[:3, 3]
        object_direction = direction @ to_object[:3, :3].T
        t, object_normals, missed = _INTERSECT[type(shape)](shape, object_origin, object_direction)
        unresolved += missed
        closer = t < best_t
        best_t = np.where(closer, t, best_t)
        best_shape = np.where(closer, index, best_shape)
        # Normals go to eye space by the inverse transpose, then back to unit length.
        normal_matrix = to_object[:3, :3].T
        transformed = object_normals[closer] @ normal_matrix.T
        eye_normals[closer] = transformed / np.linalg.norm(transformed, axis=1, keepdims=True)

    clear = np.clip(np.asarray(clear_color, dtype=np.float64), 0.0, 1.0)
    color = np.broadcast_to(clear, (height, width, 4)).copy()
    points_image = np.full((height, width, 3), np.nan)
    normals_image = np.full((height, width, 3), np.nan)
    shape_image = np.full((height, width), -1)
    back_image = np.zeros((height, width), bool)
    hit = best_shape >= 0
    points = origin + np.where(hit, best_t, 0.0)[:, None] * direction
    back = hit & (np.einsum("ij,ij->i", eye_normals, direction) > 0)
    for index, shape in enumerate(shapes):
        for facing_back in (False, True):
            select = (best_shape == index) & (back == facing_back)
            if not select.any():
                continue
            material = shape.material or gl_default_material()
            normals = eye_normals[select]
            if facing_back and light_model.two_side:
                material = shape.back_material or material
                normals = -normals
            lit = evaluate(points[select], normals, lights, material, light_model)
            color[rows[select], cols[select]] = lit.color
            normals_image[rows[select], cols[select]] = normals
    points_image[rows[hit], cols[hit]] = points[hit]
    shape_image[rows, cols] = best_shape
    back_image[rows, cols] = back
    return Rendering(
        image=quantize(color),
        mask=shape_image >= 0,
        color=color,
        points=points_image,
        normals=normals_image,
        shape_index=shape_image,
        back_facing=back_image,
        unresolved=unresolved,
    )
