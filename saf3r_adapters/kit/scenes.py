"""Scene layouts that calibration (profiling) and evaluation both read: ETH3D's scene list and left-out views (as
DA3-Bench, ``depth_anything_3/utils/constants.py``), COLMAP text files, and the one frame-sampling rule."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from saf3r_adapters.core.errors import Saf3rError

ETH3D_SCENES = ("courtyard", "electro", "kicker", "pipes", "relief", "delivery_area", "facade", "office",
                "playground", "relief_2", "terrains")
ETH3D_FILTER_KEYS = {
    "delivery_area": ["711.JPG", "712.JPG", "713.JPG", "714.JPG"],
    "electro": ["9289.JPG", "9290.JPG", "9291.JPG", "9292.JPG", "9293.JPG", "9298.JPG"],
    "playground": ["587.JPG", "588.JPG", "589.JPG", "590.JPG", "591.JPG", "592.JPG"],
    "relief": [f"{i}.JPG" for i in range(427, 439)],
    "relief_2": [f"{i}.JPG" for i in range(458, 469)],
}


def uniform_frame_indices(num_frames: int, max_frames: int | None) -> list[int]:
    """The frames a scene of ``num_frames`` keeps under SAF3R's ``sample_mode: uniform``: all of them if there are
    at most ``max_frames``, else ``np.linspace(0, num_frames - 1, max_frames).astype(int)`` (first and last kept,
    positions rounded down). The one frame-sampling rule of saf3r: evaluation scenes and calibration scenes use it."""
    if max_frames is None or num_frames <= max_frames:
        return list(range(num_frames))
    if max_frames < 1:
        raise Saf3rError(f"max frame count must be >= 1, got {max_frames}")
    return np.linspace(0, num_frames - 1, max_frames).astype(int).tolist()


def parse_colmap_cameras(path: Path) -> dict[str, tuple[tuple[float, float, float, float], tuple[int, int]]]:
    """COLMAP ``cameras.txt`` → ``{camera_id: ((fx, fy, cx, cy), (width, height))}``, reading params 0–3 as
    fx, fy, cx, cy as DA3-Bench does (right for PINHOLE, OPENCV and the THIN_PRISM_FISHEYE of ETH3D's jpg
    calibration)."""
    cameras = {}
    for line in path.read_text().splitlines():
        parts = line.split()
        if not parts or parts[0].startswith("#") or len(parts) < 8:
            continue
        cameras[parts[0]] = (tuple(float(p) for p in parts[4:8]), (int(float(parts[2])), int(float(parts[3]))))
    return cameras


def parse_colmap_images(path: Path) -> dict[str, tuple[list[float], list[float], str]]:
    """COLMAP ``images.txt`` → ``{name: (qvec wxyz, tvec, camera_id)}`` in file order; each image is two lines
    (pose, then 2D points, possibly empty)."""
    lines = [line for line in path.read_text().splitlines() if not line.startswith("#")]
    images = {}
    for pose_line in lines[::2]:
        parts = pose_line.split()
        if len(parts) < 10:
            continue
        images[parts[9]] = ([float(p) for p in parts[1:5]], [float(p) for p in parts[5:8]], parts[8])
    return images
