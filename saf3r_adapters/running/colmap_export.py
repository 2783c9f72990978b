"""A :class:`~saf3r_adapters.kit.prediction.Prediction` as a COLMAP model with multi-view tracks (via ``pycolmap``).

Feed-forward models give every pixel a 3D point but no correspondences. Tracks are made from the geometry itself:

1. Each frame is cut into ``cell × cell`` pixel cells; a confident pixel (:func:`~saf3r_adapters.running.exports.confident_mask`)
   at the centre of a cell not yet observed is a candidate, with its world point ``X``.
2. ``X`` is projected into every other frame ``j``; the pixel ``q_j`` it lands on is a candidate observation when
   its own world point ``Y_j`` projects back into the source frame within ``max_reproj_px`` pixels of the source
   pixel (forward-backward consistency: occluded or inconsistent views fail it).
3. The 3D point is the mean of the agreeing pixels' world points; an observation is kept where that point projects
   within ``max_reproj_px`` of its pixel, and the point is kept when at least ``min_track_length`` (≥ 2)
   observations remain. Every cell that took part is marked observed, so a surface patch becomes one track.

COLMAP conventions: one ``PINHOLE`` camera per image (``fx, fy, cx, cy``), ``cam_from_world`` as saf3r's
(OpenCV axes), and pixel coordinates with the image's top-left *corner* at (0, 0), so saf3r's pixel centres (integer
coordinates, :mod:`saf3r_adapters.kit.prediction`) are shifted by +0.5 in the principal point and in every keypoint.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np

from saf3r_adapters.core.errors import Saf3rError
from saf3r_adapters.running.exports import confident_mask
from saf3r_adapters.kit.prediction import Prediction

COLMAP_PIXEL_OFFSET = 0.5  # saf3r pixel centres are integers, COLMAP's are at +0.5
DEFAULT_MAX_REPROJ_PX = 2.0
DEFAULT_CELL_PX = 8
DEFAULT_MIN_TRACK_LENGTH = 2
COLMAP_FOLDER = "colmap"


def require_pycolmap():
    """``pycolmap``, or a one-line :class:`Saf3rError` with the install command."""
    try:
        import pycolmap
    except ImportError:
        raise Saf3rError('--export colmap needs pycolmap: pip install "saf3r[colmap]" (or pip install pycolmap)') \
            from None
    return pycolmap


@dataclass
class Tracks:
    """Multi-view tracks: ``points [P, 3]`` float64 world points, ``colors [P, 3]`` uint8, and for observation
    ``k`` its point ``obs_point [K]``, frame ``obs_frame [K]`` and pixel ``obs_xy [K, 2]`` (saf3r pixel-centre
    coordinates: column, row)."""

    points: np.ndarray
    colors: np.ndarray
    obs_point: np.ndarray
    obs_frame: np.ndarray
    obs_xy: np.ndarray


def project(points: np.ndarray, cam_from_world: np.ndarray, intrinsics: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Pixel coordinates ``[N, 2]`` (saf3r pixel centres) and camera z ``[N]`` of world ``points [N, 3]`` in one
    camera (``cam_from_world [3, 4]``, ``intrinsics [3, 3]``)."""
    cam = points @ cam_from_world[:, :3].T + cam_from_world[:, 3]
    z = cam[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        xy = (cam[:, :2] / z[:, None]) * intrinsics[[0, 1], [0, 1]] + intrinsics[:2, 2]
    return xy, z


def build_tracks(pred: Prediction, conf_percentile: float = 40.0, max_reproj_px: float = DEFAULT_MAX_REPROJ_PX,
                 cell_px: int = DEFAULT_CELL_PX, min_track_length: int = DEFAULT_MIN_TRACK_LENGTH) -> Tracks:
    """Tracks from ``pred``'s world points and cameras (module docstring). Deterministic: frames and cells are
    visited in order."""
    if min_track_length < 2:
        raise Saf3rError(f"a track needs at least 2 views, got min_track_length={min_track_length}")
    if max_reproj_px <= 0 or cell_px < 1:
        raise Saf3rError(f"max_reproj_px must be > 0 and cell_px >= 1, got {max_reproj_px} and {cell_px}")
    s, h, w = pred.depth.shape
    keep, _ = confident_mask(pred, conf_percentile)
    world = pred.world_points.astype(np.float64)
    cams = pred.cam_from_world.astype(np.float64)
    intr = pred.intrinsics.astype(np.float64)
    cells_hw = (-(-h // cell_px), -(-w // cell_px))
    observed = np.zeros((s, *cells_hw), dtype=bool)
    rows = np.minimum(np.arange(cells_hw[0]) * cell_px + cell_px // 2, h - 1)
    cols = np.minimum(np.arange(cells_hw[1]) * cell_px + cell_px // 2, w - 1)
    grid_v, grid_u = (a.ravel() for a in np.meshgrid(rows, cols, indexing="ij"))
    points, colors, obs_point, obs_frame, obs_xy = [], [], [], [], []
    for src in range(s):
        cand = keep[src, grid_v, grid_u] & ~observed[src, grid_v // cell_px, grid_u // cell_px]
        v0, u0 = grid_v[cand], grid_u[cand]
        if not len(v0):
            continue
        x_src = world[src, v0, u0]  # [N, 3]
        src_xy = np.stack([u0, v0], axis=1).astype(np.float64)
        # member pixels per view: [S, N] integer pixel (row, col), valid flag
        qv = np.zeros((s, len(v0)), dtype=np.int64)
        qu = np.zeros((s, len(v0)), dtype=np.int64)
        agree = np.zeros((s, len(v0)), dtype=bool)
        qv[src], qu[src], agree[src] = v0, u0, True
        for dst in range(s):
            if dst == src:
                continue
            xy, z = project(x_src, cams[dst], intr[dst])
            ok = (z > 0) & np.isfinite(xy).all(axis=1)
            q = np.rint(np.where(ok[:, None], xy, -1)).astype(np.int64)
            ok &= (q[:, 0] >= 0) & (q[:, 0] < w) & (q[:, 1] >= 0) & (q[:, 1] < h)
            qu_d, qv_d = np.where(ok, q[:, 0], 0), np.where(ok, q[:, 1], 0)
            ok &= keep[dst, qv_d, qu_d] & ~observed[dst, qv_d // cell_px, qu_d // cell_px]
            back, zb = project(world[dst, qv_d, qu_d], cams[src], intr[src])
            ok &= (zb > 0) & (np.linalg.norm(back - src_xy, axis=1) <= max_reproj_px)
            qv[dst], qu[dst], agree[dst] = qv_d, qu_d, ok
        members = world[np.arange(s)[:, None], qv, qu]  # [S, N, 3]
        x_mean = (members * agree[..., None]).sum(0) / np.maximum(agree.sum(0), 1)[:, None]
        for view in range(s):  # observations where the mean point reprojects within the threshold
            xy, z = project(x_mean, cams[view], intr[view])
            err = np.linalg.norm(xy - np.stack([qu[view], qv[view]], axis=1), axis=1)
            agree[view] &= (z > 0) & (err <= max_reproj_px)
        track = agree.sum(0) >= min_track_length
        # one observation per cell and view: a later candidate of this frame whose pixel lands in a cell already
        # taken by an earlier one (same view) is dropped from that view
        for view in range(s):
            taken = np.flatnonzero(agree[view] & track)
            cell = (qv[view, taken] // cell_px) * cells_hw[1] + qu[view, taken] // cell_px
            _, first = np.unique(cell, return_index=True)
            drop = np.setdiff1d(np.arange(len(taken)), first)
            agree[view, taken[drop]] = False
        track &= agree.sum(0) >= min_track_length
        for view in range(s):
            sel = agree[view] & track
            observed[view, qv[view, sel] // cell_px, qu[view, sel] // cell_px] = True
        observed[src, v0 // cell_px, u0 // cell_px] = True  # tried: not a candidate again
        base = sum(len(p) for p in points)
        index = np.full(len(v0), -1, dtype=np.int64)
        index[track] = base + np.arange(track.sum())
        points.append(x_mean[track])
        colors.append(pred.images[src, v0[track], u0[track]])
        view_idx, cand_idx = np.nonzero(agree & track[None])
        obs_point.append(index[cand_idx])
        obs_frame.append(view_idx)
        obs_xy.append(np.stack([qu[view_idx, cand_idx], qv[view_idx, cand_idx]], axis=1).astype(np.float64))
    if not points:
        return Tracks(np.zeros((0, 3)), np.zeros((0, 3), np.uint8), np.zeros(0, np.int64), np.zeros(0, np.int64),
                      np.zeros((0, 2)))
    return Tracks(np.concatenate(points), np.concatenate(colors).astype(np.uint8), np.concatenate(obs_point),
                  np.concatenate(obs_frame), np.concatenate(obs_xy))


def to_reconstruction(pred: Prediction, names: Sequence[str], tracks: Tracks):
    """A ``pycolmap.Reconstruction``: camera and image ``i + 1`` for frame ``i`` (``PINHOLE``, COLMAP pixel
    convention), the points of ``tracks`` with their observations as keypoints of each image."""
    pycolmap = require_pycolmap()
    s, h, w = pred.depth.shape
    rec = pycolmap.Reconstruction()
    for frame in range(s):
        k = pred.intrinsics[frame].astype(np.float64)
        camera = pycolmap.Camera(model="PINHOLE", width=w, height=h, camera_id=frame + 1,
                                 params=[k[0, 0], k[1, 1], k[0, 2] + COLMAP_PIXEL_OFFSET,
                                         k[1, 2] + COLMAP_PIXEL_OFFSET])
        rec.add_camera_with_trivial_rig(camera)
        mine = np.flatnonzero(tracks.obs_frame == frame)
        keypoints = tracks.obs_xy[mine] + COLMAP_PIXEL_OFFSET
        image = pycolmap.Image(name=str(names[frame]), keypoints=keypoints.reshape(-1, 2), camera_id=frame + 1,
                               image_id=frame + 1)
        rec.add_image_with_trivial_frame(image, pycolmap.Rigid3d(pred.cam_from_world[frame].astype(np.float64)))
    point_ids = [rec.add_point3D(xyz, pycolmap.Track(), color) for xyz, color in zip(tracks.points, tracks.colors)]
    keypoint_index = np.zeros(len(tracks.obs_frame), dtype=np.int64)
    for frame in range(s):
        mine = np.flatnonzero(tracks.obs_frame == frame)
        keypoint_index[mine] = np.arange(len(mine))
    for point, frame, kp in zip(tracks.obs_point, tracks.obs_frame, keypoint_index):
        rec.add_observation(point_ids[point], pycolmap.TrackElement(int(frame) + 1, int(kp)))
    rec.update_point_3d_errors()
    return rec


def bundle_adjust(rec) -> None:
    """Refine every image pose and 3D point of ``rec`` in place with pycolmap's bundle adjuster (Ceres), intrinsics
    fixed (the model's own), the gauge fixed by two camera poses."""
    pycolmap = require_pycolmap()
    options = pycolmap.BundleAdjustmentOptions()
    options.refine_focal_length = False
    options.refine_principal_point = False
    options.refine_extra_params = False
    options.print_summary = False
    config = pycolmap.BundleAdjustmentConfig()
    for image_id in rec.reg_image_ids():
        config.add_image(image_id)
    config.fix_gauge(pycolmap.BundleAdjustmentGauge.TWO_CAMS_FROM_WORLD)
    # the adjuster itself, not pycolmap.bundle_adjustment, which logs a banner to stderr at every call
    pycolmap.create_default_bundle_adjuster(options, config, rec).solve()
    rec.update_point_3d_errors()


def export_colmap(out_dir: Path, pred: Prediction, names: Sequence[str], conf_percentile: float = 40.0,
                  max_reproj_px: float = DEFAULT_MAX_REPROJ_PX, ba: bool = False) -> dict:
    """Write ``out_dir/colmap/`` (``cameras.bin``, ``images.bin``, ``points3D.bin``, … as pycolmap writes them) and
    return what it holds: counts, mean track length, mean reprojection error (pixels) before and after BA."""
    tracks = build_tracks(pred, conf_percentile, max_reproj_px)
    rec = to_reconstruction(pred, names, tracks)
    record = {"folder": COLMAP_FOLDER, "max_reproj_px": max_reproj_px, "min_track_length": DEFAULT_MIN_TRACK_LENGTH,
              "cell_px": DEFAULT_CELL_PX, "images": rec.num_images(), "points3D": rec.num_points3D(),
              "mean_track_length": float(rec.compute_mean_track_length()) if rec.num_points3D() else 0.0,
              "mean_reproj_px": float(rec.compute_mean_reprojection_error()), "bundle_adjusted": ba}
    if ba:
        if rec.num_points3D() == 0:
            raise Saf3rError("--ba: no multi-view track to adjust (no point agrees in 2 views)")
        bundle_adjust(rec)
        record["mean_reproj_px_after_ba"] = float(rec.compute_mean_reprojection_error())
    folder = Path(out_dir) / COLMAP_FOLDER
    folder.mkdir()
    rec.write(str(folder))
    return record
