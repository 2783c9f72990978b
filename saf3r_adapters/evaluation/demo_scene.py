"""A procedural multi-view scene with exact ground truth, ray-cast in numpy (no download, no GPU).

The scene is the inside of a closed room (floor, ceiling, four walls) holding a box and a sphere; every surface
has its own procedural texture (checkers, stripes, value noise) under Lambert shading, so views have features to
match. Cameras look at the room centre from an arc around it. World frame: y points down (so upright OpenCV
cameras have their y axis along world y), metres.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

ROOM_MIN, ROOM_MAX = np.array([-2.0, -1.2, -2.0]), np.array([2.0, 1.2, 2.0])  # y = 1.2 is the floor
BOX_MIN, BOX_MAX = np.array([-1.1, 0.4, -0.9]), np.array([-0.3, 1.2, -0.1])
SPHERE_CENTER, SPHERE_RADIUS = np.array([0.6, 0.75, 0.2]), 0.45
LIGHT = np.array([0.3, -1.0, 0.2]) / np.linalg.norm([0.3, -1.0, 0.2])  # towards the light (up and to the side)


@dataclass
class DemoScene:
    """``images [S, H, W, 3]`` uint8 RGB, ``depth [S, H, W]`` float32 z-depth (every pixel hits a surface),
    ``cam_from_world [S, 3, 4]`` OpenCV, ``intrinsics [S, 3, 3]``."""

    images: np.ndarray
    depth: np.ndarray
    cam_from_world: np.ndarray
    intrinsics: np.ndarray

    @property
    def num_views(self) -> int:
        return len(self.images)


def look_at(eye: np.ndarray, target: np.ndarray) -> np.ndarray:
    """OpenCV ``cam_from_world [3, 4]`` of a camera at ``eye`` looking at ``target``, image rows along world +y."""
    z = (target - eye) / np.linalg.norm(target - eye)
    x = np.cross([0.0, 1.0, 0.0], z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    rot = np.stack([x, y, z])  # rows: camera axes in world coordinates
    return np.concatenate([rot, -rot @ eye[:, None]], axis=1)


def orbit_cameras(num_views: int, arc_deg: float = 135.0, radius: float = 1.5,
                  height: float = -0.1) -> np.ndarray:
    """``[S, 3, 4]`` cameras on a horizontal arc of ``arc_deg`` around the room centre, all looking at a point
    slightly below the centre."""
    angles = np.radians(np.linspace(-arc_deg / 2, arc_deg / 2, num_views)) + math.pi / 2
    target = np.array([0.0, 0.5, 0.0])
    return np.stack([look_at(np.array([radius * math.cos(a), height, radius * math.sin(a)]), target)
                     for a in angles])


def _value_noise(uv: np.ndarray, cell: float, seed: int) -> np.ndarray:
    """Smooth noise in [0, 1] on 2D coordinates ``[..., 2]`` (bilinear interpolation of a hashed lattice)."""
    p = uv / cell
    i, f = np.floor(p), p - np.floor(p)
    f = f * f * (3 - 2 * f)

    def lattice(dx, dy):
        n = np.sin((i[..., 0] + dx) * 127.1 + (i[..., 1] + dy) * 311.7 + seed * 74.7) * 43758.5453
        return n - np.floor(n)

    top = lattice(0, 0) * (1 - f[..., 0]) + lattice(1, 0) * f[..., 0]
    bottom = lattice(0, 1) * (1 - f[..., 0]) + lattice(1, 1) * f[..., 0]
    return top * (1 - f[..., 1]) + bottom * f[..., 1]


def _checker(uv: np.ndarray, cell: float) -> np.ndarray:
    return (np.floor(uv[..., 0] / cell) + np.floor(uv[..., 1] / cell)) % 2


def _surface_color(kind: np.ndarray, point: np.ndarray, normal: np.ndarray) -> np.ndarray:
    """Albedo ``[N, 3]`` in [0, 1] per hit: ``kind`` 0..5 room faces (-x, +x, -y ceiling, +y floor, -z, +z),
    6 box, 7 sphere."""
    color = np.zeros(point.shape)
    palette = np.array([[0.85, 0.45, 0.35], [0.35, 0.6, 0.85], [0.9, 0.9, 0.85], [0.6, 0.5, 0.4],
                        [0.45, 0.75, 0.45], [0.8, 0.7, 0.35]])
    for face in range(6):
        m = kind == face
        if not m.any():
            continue
        axis = face // 2
        uv = np.delete(point[m], axis, axis=1)
        noise = _value_noise(uv, 0.18, face)[:, None]
        if face == 3:  # floor: checker board
            pattern = 0.35 + 0.65 * _checker(uv, 0.4)[:, None]
        elif face == 2:  # ceiling: soft noise
            pattern = 0.6 + 0.4 * noise
        else:  # walls: stripes modulated by noise
            pattern = 0.45 + 0.35 * (np.sin(uv[:, :1] * 9.0 + face) > 0) + 0.2 * noise
        color[m] = palette[face] * pattern
    m = kind == 6
    if m.any():
        local = point[m] - BOX_MIN
        uv = np.where(np.abs(normal[m][:, :1]) > 0.5, local[:, [1, 2]],
                      np.where(np.abs(normal[m][:, 1:2]) > 0.5, local[:, [0, 2]], local[:, [0, 1]]))
        color[m] = np.where(_checker(uv, 0.16)[:, None] > 0, [0.95, 0.8, 0.2], [0.25, 0.2, 0.6])
    m = kind == 7
    if m.any():
        d = normal[m]
        lon, lat = np.arctan2(d[:, 2], d[:, 0]), np.arcsin(np.clip(d[:, 1], -1, 1))
        bands = (np.floor(lon / (math.pi / 6)) + np.floor(lat / (math.pi / 8))) % 2
        color[m] = np.where(bands[:, None] > 0, [0.9, 0.3, 0.5], [0.2, 0.75, 0.7])
    return color


def _ray_box(origin, direction, lo, hi):
    """Rays ``[N, 3]`` through an axis-aligned box (slab method): entry and exit distance and the axis of the face
    crossed at each; no hit where entry > exit."""
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / direction
        t0, t1 = (lo - origin) * inv, (hi - origin) * inv
    near, far = np.minimum(t0, t1), np.maximum(t0, t1)
    return near.max(axis=1), far.min(axis=1), near.argmax(axis=1), far.argmin(axis=1)


def render(cam_from_world: np.ndarray, intrinsics: np.ndarray, height: int, width: int) -> tuple[np.ndarray,
                                                                                                  np.ndarray]:
    """Ray-cast views: ``[S, 3, 4]`` cameras, ``[S, 3, 3]`` intrinsics → ``(images [S, H, W, 3] uint8,
    depth [S, H, W] float32)``."""
    images, depths = [], []
    v, u = np.meshgrid(np.arange(height, dtype=np.float64), np.arange(width, dtype=np.float64), indexing="ij")
    for pose, k in zip(cam_from_world, intrinsics):
        rot, trans = pose[:, :3], pose[:, 3]
        eye = -rot.T @ trans
        rays_cam = np.stack([(u - k[0, 2]) / k[0, 0], (v - k[1, 2]) / k[1, 1], np.ones_like(u)], -1).reshape(-1, 3)
        direction = rays_cam @ rot  # world directions with camera z = 1, so the hit distance t is the z-depth
        origin = np.broadcast_to(eye, direction.shape)
        # room interior: the exit distance of the enclosing box
        rows = np.arange(len(direction))
        _, t, _, exit_axis = _ray_box(origin, direction, ROOM_MIN, ROOM_MAX)
        kind = exit_axis * 2 + (direction[rows, exit_axis] > 0)
        normal = np.zeros_like(direction)
        normal[rows, exit_axis] = -np.sign(direction[rows, exit_axis])
        # box
        t_in, t_out, entry_axis, _ = _ray_box(origin, direction, BOX_MIN, BOX_MAX)
        hit = (t_in <= t_out) & (t_in > 1e-6) & (t_in < t)
        t[hit], kind[hit] = t_in[hit], 6
        normal[hit] = 0
        normal[hit, entry_axis[hit]] = -np.sign(direction[hit, entry_axis[hit]])
        # sphere
        oc = origin - SPHERE_CENTER
        a = np.sum(direction ** 2, axis=1)
        b = 2 * np.sum(oc * direction, axis=1)
        disc = b * b - 4 * a * (np.sum(oc ** 2, axis=1) - SPHERE_RADIUS ** 2)
        t_sphere = np.where(disc >= 0, (-b - np.sqrt(np.maximum(disc, 0))) / (2 * a), np.inf)
        hit = (t_sphere > 1e-6) & (t_sphere < t)
        t[hit], kind[hit] = t_sphere[hit], 7
        point = origin + t[:, None] * direction
        normal[hit] = (point[hit] - SPHERE_CENTER) / SPHERE_RADIUS
        shade = 0.35 + 0.65 * np.clip(np.sum(normal * LIGHT, axis=1), 0, 1)
        color = _surface_color(kind, point, normal) * shade[:, None]
        images.append((np.clip(color, 0, 1) * 255).round().astype(np.uint8).reshape(height, width, 3))
        depths.append(t.reshape(height, width).astype(np.float32))
    return np.stack(images), np.stack(depths)


def render_demo_scene(num_views: int = 8, height: int = 140, width: int = 182, arc_deg: float = 135.0,
                      fov_deg: float = 70.0) -> DemoScene:
    """The demo scene: ``num_views`` views of ``height × width`` pixels, horizontal field of view ``fov_deg``."""
    focal = (width / 2) / math.tan(math.radians(fov_deg) / 2)
    k = np.array([[focal, 0, (width - 1) / 2], [0, focal, (height - 1) / 2], [0, 0, 1]])
    cams = orbit_cameras(num_views, arc_deg)
    intrinsics = np.repeat(k[None], num_views, axis=0)
    images, depth = render(cams, intrinsics, height, width)
    return DemoScene(images=images, depth=depth, cam_from_world=cams.astype(np.float32),
                     intrinsics=intrinsics.astype(np.float32))


def write_scene(scene: DemoScene, folder: Path) -> list[Path]:
    """Write ``folder/images/view_XX.png`` and ``folder/ground_truth.npz`` (``depth``, ``cam_from_world``,
    ``intrinsics``); returns the image paths in view order."""
    from PIL import Image

    folder = Path(folder)
    (folder / "images").mkdir(parents=True, exist_ok=True)
    paths = []
    for i, image in enumerate(scene.images):
        paths.append(folder / "images" / f"view_{i:02d}.png")
        Image.fromarray(image).save(paths[-1])
    np.savez_compressed(folder / "ground_truth.npz", depth=scene.depth, cam_from_world=scene.cam_from_world,
                        intrinsics=scene.intrinsics)
    return paths
