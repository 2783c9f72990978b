"""Writing a :class:`~saf3r_adapters.kit.prediction.Prediction` to files: a coloured point cloud (PLY, via plyfile), a
scene with points and camera frustums (GLB, via trimesh), cameras (JSON) and depth / confidence (NPZ).

Cameras are OpenCV camera-from-world (x right, y down, z forward; see :mod:`saf3r_adapters.kit.prediction`). The PLY
and NPZ are in the model's world frame; the GLB is in glTF axes (x right, y up, z backward) centred on the points,
``x_glb = A @ [x_world, 1]`` with ``A`` stored in ``cameras.json`` as ``world_to_glb``.
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from saf3r_adapters.kit.prediction import Prediction, invert_rigid

CAMERA_CONVENTION = ("OpenCV camera-from-world: x_cam = R @ x_world + t with cam_from_world = [R | t]; camera axes "
                     "x right, y down, z forward; intrinsics in pixels of the processed image (width x height), "
                     "pixel centres at integer coordinates")
EXPORT_FILES = {"ply": "points.ply", "glb": "scene.glb", "cameras": "cameras.json", "npz": "depth.npz"}


@dataclass
class PointCloud:
    """Points kept for export: ``points [M, 3]`` float32 world coordinates, ``colors [M, 3]`` uint8 RGB,
    ``conf [M]`` float32, ``frame [M]`` int32 source frame, and the confidence threshold used."""

    points: np.ndarray
    colors: np.ndarray
    conf: np.ndarray
    frame: np.ndarray
    conf_threshold: float


def confident_mask(pred: Prediction, conf_percentile: float = 40.0) -> tuple[np.ndarray, float]:
    """``([S, H, W] bool, threshold)``: pixels whose confidence is at least the ``conf_percentile``-th percentile
    of the scene's confidences (DA3's export default is 40) and whose depth and world point are finite (depth > 0)."""
    valid = np.isfinite(pred.depth) & (pred.depth > 0) & np.isfinite(pred.world_points).all(axis=-1)
    valid &= np.isfinite(pred.conf)
    threshold = float(np.percentile(pred.conf[valid], conf_percentile)) if valid.any() else float("inf")
    return valid & (pred.conf >= threshold), threshold


def confident_points(pred: Prediction, conf_percentile: float = 40.0, max_points: int = 2_000_000,
                     seed: int = 0) -> PointCloud:
    """The pixels of :func:`confident_mask`, randomly thinned to ``max_points`` (seeded)."""
    keep, threshold = confident_mask(pred, conf_percentile)
    frame = np.broadcast_to(np.arange(pred.num_frames, dtype=np.int32)[:, None, None], keep.shape)[keep]
    cloud = PointCloud(points=pred.world_points[keep].astype(np.float32), colors=pred.images[keep],
                       conf=pred.conf[keep].astype(np.float32), frame=frame, conf_threshold=threshold)
    if len(cloud.points) > max_points:
        pick = np.sort(np.random.default_rng(seed).choice(len(cloud.points), max_points, replace=False))
        cloud = PointCloud(cloud.points[pick], cloud.colors[pick], cloud.conf[pick], cloud.frame[pick], threshold)
    return cloud


def write_ply(path: Path, cloud: PointCloud) -> None:
    """Binary little-endian PLY: vertex ``x, y, z`` (float32), ``red, green, blue`` (uint8), ``confidence``
    (float32), ``frame`` (int32)."""
    from plyfile import PlyData, PlyElement

    vertex = np.empty(len(cloud.points), dtype=[("x", "f4"), ("y", "f4"), ("z", "f4"), ("red", "u1"),
                                                ("green", "u1"), ("blue", "u1"), ("confidence", "f4"),
                                                ("frame", "i4")])
    for axis, name in enumerate("xyz"):
        vertex[name] = cloud.points[:, axis]
    for channel, name in enumerate(("red", "green", "blue")):
        vertex[name] = cloud.colors[:, channel]
    vertex["confidence"], vertex["frame"] = cloud.conf, cloud.frame
    PlyData([PlyElement.describe(vertex, "vertex")]).write(str(path))


def world_to_glb(points: np.ndarray) -> np.ndarray:
    """``4×4`` transform from the world frame to glTF axes (y and z negated), centred on the points' median."""
    flip = np.diag([1.0, -1.0, -1.0, 1.0])
    center = np.median(points, axis=0) * [1, -1, -1] if len(points) else np.zeros(3)
    flip[:3, 3] = -center
    return flip


def camera_frustums(pred: Prediction, size: float) -> list[np.ndarray]:
    """Per camera ``[8, 2, 3]`` world-frame line segments: centre to the four image corners at depth ``size``,
    and the rectangle joining the corners; cameras whose intrinsics or pose are not finite are left out."""
    h, w = pred.image_hw
    corners = np.array([[0, 0], [w - 1, 0], [w - 1, h - 1], [0, h - 1]], dtype=np.float64)
    world_from_cam = invert_rigid(pred.cam_from_world.astype(np.float64))
    frustums = []
    for k, pose in zip(pred.intrinsics.astype(np.float64), world_from_cam):
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            rays = np.stack([(corners[:, 0] - k[0, 2]) / k[0, 0], (corners[:, 1] - k[1, 2]) / k[1, 1],
                             np.ones(4)], axis=1)
            plane = (rays * size) @ pose[:3, :3].T + pose[:3, 3]
        centre = np.broadcast_to(pose[:3, 3], (4, 3))
        ring = [0, 1, 2, 3, 0]
        segments = np.concatenate([np.stack([centre, plane], axis=1),
                                   np.stack([plane[ring[:-1]], plane[ring[1:]]], axis=1)])
        if np.isfinite(segments).all():
            frustums.append(segments)
    return frustums


def scene_extent(points: np.ndarray) -> float:
    """Diagonal of the 5–95th percentile box of the points (1.0 when that is not a positive number)."""
    if len(points) < 2:
        return 1.0
    extent = float(np.linalg.norm(np.percentile(points, 95, axis=0) - np.percentile(points, 5, axis=0)))
    return extent if np.isfinite(extent) and extent > 0 else 1.0


def write_glb(path: Path, pred: Prediction, cloud: PointCloud, transform: np.ndarray) -> None:
    """GLB scene: node ``points`` (coloured point cloud) and one line set ``camera_<i>`` per frustum, sized at 5% of
    the scene extent (the 5–95th percentile box diagonal)."""
    import trimesh

    scene = trimesh.Scene()
    points = trimesh.transform_points(cloud.points.astype(np.float64), transform)
    if len(points):
        colors = np.concatenate([cloud.colors, np.full((len(points), 1), 255, np.uint8)], axis=1)
        scene.add_geometry(trimesh.PointCloud(points, colors=colors), geom_name="points")
    size = 0.05 * scene_extent(cloud.points)
    for i, segments in enumerate(camera_frustums(pred, size)):
        lines = trimesh.load_path(trimesh.transform_points(segments.reshape(-1, 3), transform).reshape(-1, 2, 3))
        lines.colors = np.tile([230, 60, 40, 255], (len(lines.entities), 1))
        scene.add_geometry(lines, geom_name=f"camera_{i:03d}")
    scene.export(str(path), file_type="glb")


def cameras_record(pred: Prediction, names: Sequence[str], transform: np.ndarray | None = None) -> dict[str, Any]:
    """The content of ``cameras.json``: the convention, the processed image size, and per image its name,
    ``cam_from_world`` (3×4) and ``intrinsics`` (3×3)."""
    h, w = pred.image_hw
    record: dict[str, Any] = {"convention": CAMERA_CONVENTION, "width": w, "height": h, "images": [
        {"name": name, "cam_from_world": pred.cam_from_world[i].astype(float).tolist(),
         "intrinsics": pred.intrinsics[i].astype(float).tolist()} for i, name in enumerate(names)]}
    if transform is not None:
        record["world_to_glb"] = transform.tolist()
    return record


def write_npz(path: Path, pred: Prediction, names: Sequence[str]) -> None:
    """``depth [S, H, W]``, ``conf [S, H, W]``, ``cam_from_world [S, 3, 4]``, ``intrinsics [S, 3, 3]`` (float32)
    and ``names [S]`` (str)."""
    np.savez_compressed(path, depth=pred.depth.astype(np.float32), conf=pred.conf.astype(np.float32),
                        cam_from_world=pred.cam_from_world.astype(np.float32),
                        intrinsics=pred.intrinsics.astype(np.float32), names=np.asarray(list(names), dtype=str))


def export_prediction(out_dir: Path, pred: Prediction, names: Sequence[str], conf_percentile: float = 40.0,
                      max_points: int = 2_000_000, seed: int = 0) -> dict[str, Any]:
    """Write every export of one prediction into ``out_dir`` (which must exist): ``points.ply``, ``scene.glb``,
    ``cameras.json``, ``depth.npz``; ``seed`` drives the thinning to ``max_points``. Returns the file names and
    point-cloud statistics."""
    if len(names) != pred.num_frames:
        raise ValueError(f"{len(names)} image names for {pred.num_frames} frames")
    out_dir = Path(out_dir)
    cloud = confident_points(pred, conf_percentile, max_points, seed)
    transform = world_to_glb(cloud.points.astype(np.float64))
    write_ply(out_dir / EXPORT_FILES["ply"], cloud)
    write_glb(out_dir / EXPORT_FILES["glb"], pred, cloud, transform)
    (out_dir / EXPORT_FILES["cameras"]).write_text(json.dumps(cameras_record(pred, names, transform), indent=1))
    write_npz(out_dir / EXPORT_FILES["npz"], pred, names)
    return {"files": dict(EXPORT_FILES), "points": int(len(cloud.points)), "conf_percentile": conf_percentile,
            "conf_threshold": cloud.conf_threshold}
