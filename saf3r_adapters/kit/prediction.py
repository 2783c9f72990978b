"""The model-independent record of one reconstructed scene, and the camera geometry shared by exports and metrics.

Camera convention everywhere in saf3r: **OpenCV**. Camera axes: x right, y down, z forward (the viewing
direction). ``cam_from_world`` is the 3×4 matrix ``[R | t]`` with ``x_cam = R @ x_world + t`` (what DA3 and VGGT
call *extrinsics*, COLMAP/pycolmap call ``cam_from_world``; Pi3 and MapAnything return its inverse). Intrinsics
``K`` map camera points to pixels of the processed image: ``u = fx * x / z + cx``, ``v = fy * y / z + cy``, with
pixel centres at integer coordinates (pixel (0, 0) is the centre of the top-left pixel).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class Prediction:
    """One scene as a model reconstructed it (numpy, batch dimension removed, S frames of H×W pixels).

    Attributes:
        depth: ``[S, H, W]`` float32 z-depth along each camera's optical axis, in the model's units (an unknown
            global scale for models without metric output).
        conf: ``[S, H, W]`` float32 per-pixel confidence, larger is more confident; the range is model-specific
            (DA3, VGGT and MapAnything: ``1 + exp(x)``, so >= 1; π³: logits, as SAF3R's evaluation reads them).
        cam_from_world: ``[S, 3, 4]`` float32 OpenCV camera-from-world ``[R | t]`` (module docstring).
        intrinsics: ``[S, 3, 3]`` float32 pinhole intrinsics of the ``[H, W]`` processed image.
        world_points: ``[S, H, W, 3]`` float32 per-pixel 3D points in world coordinates: the model's own point
            map where its authors use it (π³, MapAnything), else :func:`unproject_depth` of depth, intrinsics and
            cam_from_world (DA3; VGGT, whose README finds this more accurate than its point head).
        images: ``[S, H, W, 3]`` uint8 RGB of the processed input frames (what the model saw), for colouring.
    """

    depth: np.ndarray
    conf: np.ndarray
    cam_from_world: np.ndarray
    intrinsics: np.ndarray
    world_points: np.ndarray
    images: np.ndarray

    def __post_init__(self):
        s, h, w = self.depth.shape
        expected = {"conf": (s, h, w), "cam_from_world": (s, 3, 4), "intrinsics": (s, 3, 3),
                    "world_points": (s, h, w, 3), "images": (s, h, w, 3)}
        for name, shape in expected.items():
            if getattr(self, name).shape != shape:
                raise ValueError(f"Prediction.{name} has shape {getattr(self, name).shape}, expected {shape} "
                                 f"(depth is {self.depth.shape})")

    @property
    def num_frames(self) -> int:
        return self.depth.shape[0]

    @property
    def image_hw(self) -> tuple[int, int]:
        return self.depth.shape[1], self.depth.shape[2]


def to_homogeneous(cam_from_world: np.ndarray) -> np.ndarray:
    """``[..., 3, 4]`` or ``[..., 4, 4]`` → ``[..., 4, 4]`` with last row ``[0, 0, 0, 1]``."""
    if cam_from_world.shape[-2:] == (4, 4):
        return cam_from_world
    out = np.zeros(cam_from_world.shape[:-2] + (4, 4), dtype=cam_from_world.dtype)
    out[..., :3, :] = cam_from_world
    out[..., 3, 3] = 1
    return out


def invert_rigid(pose: np.ndarray) -> np.ndarray:
    """Closed-form inverse of rigid transforms ``[..., 3|4, 4]`` (``[R | t]`` → ``[Rᵀ | -Rᵀ t]``), returned ``4×4``:
    camera-from-world ↔ world-from-camera."""
    rot_t = np.swapaxes(pose[..., :3, :3], -1, -2)
    return to_homogeneous(np.concatenate([rot_t, -rot_t @ pose[..., :3, 3:4]], axis=-1))


def camera_centers(cam_from_world: np.ndarray) -> np.ndarray:
    """``[..., 3|4, 4]`` camera-from-world → ``[..., 3]`` camera centres in world coordinates (``-Rᵀ t``)."""
    rot, trans = cam_from_world[..., :3, :3], cam_from_world[..., :3, 3:4]
    return -(np.swapaxes(rot, -1, -2) @ trans)[..., 0]


def unproject_depth(depth: np.ndarray, intrinsics: np.ndarray, cam_from_world: np.ndarray) -> np.ndarray:
    """World points of every pixel.

    Args:
        depth: ``[S, H, W]`` z-depth.
        intrinsics: ``[S, 3, 3]`` (zero skew).
        cam_from_world: ``[S, 3|4, 4]`` OpenCV camera-from-world.
    Returns:
        ``[S, H, W, 3]`` float32: ``R_iᵀ (d · K_i⁻¹ [u, v, 1]ᵀ - t_i)`` for pixel centre (u, v), as VGGT's
        ``unproject_depth_map_to_point_map`` computes it.
    """
    s, h, w = depth.shape
    v, u = np.meshgrid(np.arange(h, dtype=np.float64), np.arange(w, dtype=np.float64), indexing="ij")
    fx, fy = intrinsics[:, 0, 0, None, None], intrinsics[:, 1, 1, None, None]
    cx, cy = intrinsics[:, 0, 2, None, None], intrinsics[:, 1, 2, None, None]
    d = depth.astype(np.float64)
    cam = np.stack([(u - cx) * d / fx, (v - cy) * d / fy, d], axis=-1)  # [S, H, W, 3]
    world_from_cam = invert_rigid(cam_from_world.astype(np.float64))
    rot, trans = world_from_cam[:, :3, :3], world_from_cam[:, None, None, :3, 3]
    return (np.einsum("sij,shwj->shwi", rot, cam) + trans).astype(np.float32)
