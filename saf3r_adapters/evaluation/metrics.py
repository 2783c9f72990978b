"""Evaluation metrics matching the reference implementations the SAF3R paper reports with: pose AUC (VGGT's and
DA3-Bench's conventions), ATE / ARE / RPE, reconstruction. Float64 numpy on OpenCV camera-from-world poses
``[N, 3|4, 4]``; the conventions: docs/design.md, "Metrics".
"""
from __future__ import annotations

from typing import Literal

import numpy as np

from saf3r_adapters.core.errors import Saf3rError
from saf3r_adapters.kit.prediction import Prediction, camera_centers, invert_rigid, to_homogeneous

AUC_THRESHOLDS = (30, 15, 5, 3)
"""AUC@τ thresholds in degrees, reported as ``auc30``, ``auc15``, ``auc05``, ``auc03`` (DA3-Bench key names)."""

PoseConvention = Literal["vggt", "da3"]


# ---- camera-pose AUC ------------------------------------------------------------------------------------------
def pair_index(num_frames: int) -> tuple[np.ndarray, np.ndarray]:
    """All pairs ``i < j`` in ``torch.combinations`` order: ``(0,1), (0,2), ..., (1,2), ...``."""
    i, j = np.triu_indices(num_frames, k=1)
    return i, j


def rotation_angle_deg(rot_gt: np.ndarray, rot_pred: np.ndarray, eps: float = 1e-15) -> np.ndarray:
    """``[P, 3, 3]`` × 2 → ``[P]`` angle of ``R_gtᵀ R_pred`` in degrees, as the VGGT/DA3 quaternion formula gives it
    (``1 - ⟨q, q'⟩² = (3 - tr(R_gtᵀ R_pred)) / 4``, clamped below at ``eps``)."""
    trace = np.einsum("pij,pij->p", rot_gt, rot_pred)  # tr(R_gtᵀ R_pred)
    loss = np.maximum((3.0 - trace) / 4.0, eps)
    return np.degrees(np.arccos(np.clip(1.0 - 2.0 * loss, -1.0, 1.0)))


def translation_angle_deg(t_gt: np.ndarray, t_pred: np.ndarray, eps: float = 1e-15,
                          default_err: float = 1e6) -> np.ndarray:
    """``[P, 3]`` × 2 → ``[P]`` angle between the directions in degrees, folded for the sign ambiguity
    (``min(a, |180 - a|)``); pairs whose angle is not finite get ``default_err`` radians first, as in VGGT."""
    t_pred = t_pred / (np.linalg.norm(t_pred, axis=1, keepdims=True) + eps)
    t_gt = t_gt / (np.linalg.norm(t_gt, axis=1, keepdims=True) + eps)
    with np.errstate(invalid="ignore"):
        loss = np.maximum(1.0 - np.sum(t_pred * t_gt, axis=1) ** 2, eps)
        err = np.arccos(np.sqrt(1.0 - loss))
    err = np.where(np.isfinite(err), err, default_err)
    deg = np.degrees(err)
    return np.minimum(deg, np.abs(180.0 - deg))


def relative_pose_errors(pred_cam_from_world: np.ndarray, gt_cam_from_world: np.ndarray,
                         convention: PoseConvention = "vggt") -> tuple[np.ndarray, np.ndarray]:
    """Pairwise relative rotation and translation errors (RRA, RTA) in degrees over all ``N(N-1)/2`` pairs.

    Args:
        pred_cam_from_world, gt_cam_from_world: ``[N, 3|4, 4]`` OpenCV camera-from-world.
        convention: ``"vggt"`` or ``"da3"`` (module docstring).
    Returns:
        ``(rot_err [P], trans_err [P])``, pairs in :func:`pair_index` order.
    """
    pred = to_homogeneous(np.asarray(pred_cam_from_world, dtype=np.float64))
    gt = to_homogeneous(np.asarray(gt_cam_from_world, dtype=np.float64))
    if pred.shape != gt.shape or pred.ndim != 3:
        raise Saf3rError(f"pose metrics need two [N, 3|4, 4] arrays of one N, got {pred.shape} and {gt.shape}")
    if len(pred) < 2:
        raise Saf3rError("pose metrics need at least 2 frames")
    i, j = pair_index(len(pred))
    if convention == "vggt":
        rel_pred, rel_gt = pred[i] @ invert_rigid(pred[j]), gt[i] @ invert_rigid(gt[j])
    elif convention == "da3":
        pred, gt = pred @ invert_rigid(pred[:1]), gt @ invert_rigid(gt[:1])
        rel_pred, rel_gt = invert_rigid(pred[i]) @ pred[j], invert_rigid(gt[i]) @ gt[j]
    else:
        raise Saf3rError(f"unknown pose convention {convention!r} (use 'vggt' or 'da3')")
    return (rotation_angle_deg(rel_gt[:, :3, :3], rel_pred[:, :3, :3]),
            translation_angle_deg(rel_gt[:, :3, 3], rel_pred[:, :3, 3]))


def pose_auc(rot_err: np.ndarray, trans_err: np.ndarray, max_threshold: int) -> float:
    """AUC@``max_threshold``: mean over 1° bins of the share of pairs with ``max(RRA, RTA)`` up to the bin's upper
    edge (VGGT ``calculate_auc_np``)."""
    max_err = np.maximum(rot_err, trans_err)
    histogram, _ = np.histogram(max_err, bins=np.arange(max_threshold + 1))
    return float(np.mean(np.cumsum(histogram / float(len(max_err)))))


def pose_auc_metrics(pred_cam_from_world: np.ndarray, gt_cam_from_world: np.ndarray,
                     convention: PoseConvention = "vggt") -> dict[str, float]:
    """``{"auc30", "auc15", "auc05", "auc03"}`` for one scene (see :func:`relative_pose_errors`)."""
    rot_err, trans_err = relative_pose_errors(pred_cam_from_world, gt_cam_from_world, convention)
    return auc_from_errors(rot_err, trans_err)


def auc_from_errors(rot_err: np.ndarray, trans_err: np.ndarray) -> dict[str, float]:
    """AUC keys from pooled pair errors (Co3D pools the pairs of all sequences of a category before the AUC)."""
    return {f"auc{t:02d}": pose_auc(rot_err, trans_err, t) for t in AUC_THRESHOLDS}


# ---- Sim(3) alignment -----------------------------------------------------------------------------------------
def umeyama(src: np.ndarray, dst: np.ndarray, with_scale: bool = True) -> tuple[np.ndarray, np.ndarray, float]:
    """Least-squares ``dst ≈ s · R @ src + t`` (Umeyama 1991, as ``evo.core.geometry.umeyama_alignment``).

    Args:
        src, dst: ``[N, 3]`` corresponding points.
    Returns:
        ``(R [3, 3], t [3], s)``.
    """
    src, dst = np.asarray(src, dtype=np.float64), np.asarray(dst, dtype=np.float64)
    if src.shape != dst.shape or src.ndim != 2 or src.shape[1] != 3:
        raise Saf3rError(f"Umeyama alignment needs two [N, 3] arrays, got {src.shape} and {dst.shape}")
    mean_src, mean_dst = src.mean(axis=0), dst.mean(axis=0)
    src_c, dst_c = src - mean_src, dst - mean_dst
    sigma_src = np.mean(np.sum(src_c ** 2, axis=1))
    cov = dst_c.T @ src_c / len(src)
    u, d, vt = np.linalg.svd(cov)
    if np.count_nonzero(d > np.finfo(d.dtype).eps) < 2:
        raise Saf3rError(f"Umeyama alignment is degenerate: the {len(src)} camera centres are (nearly) collinear "
                         "or coincide")
    sign = np.eye(3)
    if np.linalg.det(u) * np.linalg.det(vt) < 0:
        sign[2, 2] = -1  # a proper rotation, not a reflection
    rot = u @ sign @ vt
    scale = float(np.trace(np.diag(d) @ sign) / sigma_src) if with_scale else 1.0
    return rot, mean_dst - scale * rot @ mean_src, scale


def apply_sim3_to_cameras(cam_from_world: np.ndarray, rot: np.ndarray, trans: np.ndarray,
                          scale: float) -> np.ndarray:
    """Camera-from-world ``[N, 3|4, 4]`` of cameras moved by ``x ↦ s R x + t`` (their world frame re-expressed in
    the target's): centres ``c' = s R c + t``, orientations ``R_wc' = R R_wc``. Returns ``[N, 4, 4]``."""
    world_from_cam = invert_rigid(np.asarray(cam_from_world, dtype=np.float64))
    moved = world_from_cam.copy()
    moved[:, :3, :3] = rot @ world_from_cam[:, :3, :3]
    moved[:, :3, 3] = scale * world_from_cam[:, :3, 3] @ rot.T + trans
    return invert_rigid(moved)


def align_cameras_sim3(pred_cam_from_world: np.ndarray, gt_cam_from_world: np.ndarray, ransac: bool = True,
                       max_iters: int = 10, random_state: int | None = 42) -> tuple[np.ndarray, np.ndarray, float]:
    """Sim(3) ``(R, t, s)`` taking predicted camera centres onto ground truth, as DA3-Bench's
    ``utils/pose_align.py::align_poses_umeyama(gt, pred, ransac=True, random_state=42)`` (its recon setting).

    With ``ransac``: a first Umeyama fit sets the inlier threshold (median distance of each aligned predicted
    centre to its nearest ground-truth centre); ``max_iters`` fits on random subsets of ``max(3, ceil(N/2))``
    cameras are scored by (inlier count, mean inlier error) against same-index ground truth; the best inlier set
    (if >= 3) is refit.
    """
    ref = camera_centers(np.asarray(gt_cam_from_world, dtype=np.float64))
    est = camera_centers(np.asarray(pred_cam_from_world, dtype=np.float64))
    first = umeyama(est, ref)
    if not ransac:
        return first
    rng = np.random.default_rng(random_state)
    n = len(ref)
    subset = max(3, (n + 1) // 2)
    r0, t0, s0 = first
    aligned = s0 * est @ r0.T + t0
    threshold = float(np.median(np.min(np.linalg.norm(aligned[:, None] - ref[None], axis=-1), axis=1)))
    best, best_inliers, best_score = first, None, (-1, np.inf)
    for _ in range(max_iters):
        sample = rng.choice(np.arange(n), size=subset, replace=False)
        try:
            rot, trans, scale = umeyama(est[sample], ref[sample])
        except Saf3rError:
            continue
        errors = np.linalg.norm(scale * est @ rot.T + trans - ref, axis=1)
        inliers = errors <= threshold
        count = int(inliers.sum())
        mean_err = float(errors[inliers].mean()) if count else np.inf
        if count > best_score[0] or (count == best_score[0] and mean_err < best_score[1]):
            best, best_inliers, best_score = (rot, trans, scale), inliers, (count, mean_err)
    if best_inliers is not None and best_inliers.sum() >= 3:
        return umeyama(est[best_inliers], ref[best_inliers])
    return best


# ---- trajectory errors (ScanNet) --------------------------------------------------------------------------------
def _rotation_log_angle_deg(rot: np.ndarray) -> np.ndarray:
    """``[P, 3, 3]`` → ``[P]`` rotation angle in degrees (norm of the axis-angle vector, as evo's so3_log_angle)."""
    from scipy.spatial.transform import Rotation

    return np.degrees(Rotation.from_matrix(rot).magnitude())


def trajectory_errors(pred_cam_from_world: np.ndarray, gt_cam_from_world: np.ndarray) -> dict[str, float]:
    """``{"ate", "are", "rpe_trans", "rpe_rot"}`` (RMSE; metres of the ground truth and degrees), evo 1.34.0
    semantics with Sim(3) + origin alignment (module docstring).

    Args:
        pred_cam_from_world, gt_cam_from_world: ``[N, 3|4, 4]``, N >= 3 (Umeyama needs non-collinear centres).
    """
    est = invert_rigid(np.asarray(pred_cam_from_world, dtype=np.float64))  # camera-to-world, as evo expects
    ref = invert_rigid(np.asarray(gt_cam_from_world, dtype=np.float64))
    if est.shape != ref.shape:
        raise Saf3rError(f"trajectories differ in length: {len(est)} predicted, {len(ref)} ground-truth poses")
    rot, trans, scale = umeyama(est[:, :3, 3], ref[:, :3, 3])
    aligned = est.copy()
    aligned[:, :3, :3] = rot @ est[:, :3, :3]
    aligned[:, :3, 3] = scale * est[:, :3, 3] @ rot.T + trans
    aligned = ref[0] @ invert_rigid(aligned[0]) @ aligned  # align_origin: first pose onto the reference's
    ate = np.linalg.norm(aligned[:, :3, 3] - ref[:, :3, 3], axis=1)
    are = _rotation_log_angle_deg(np.swapaxes(aligned[:, :3, :3], 1, 2) @ ref[:, :3, :3])
    rel_ref = invert_rigid(ref[:-1]) @ ref[1:]
    rel_est = invert_rigid(aligned[:-1]) @ aligned[1:]
    error = invert_rigid(rel_ref) @ rel_est
    rmse = lambda x: float(np.sqrt(np.mean(np.square(x))))  # noqa: E731
    return {"ate": rmse(ate), "are": rmse(are), "rpe_trans": rmse(np.linalg.norm(error[:, :3, 3], axis=1)),
            "rpe_rot": rmse(_rotation_log_angle_deg(error[:, :3, :3]))}


# ---- reconstruction --------------------------------------------------------------------------------------------
def voxel_down_sample(points: np.ndarray, voxel_size: float) -> np.ndarray:
    """Mean point of every occupied voxel, voxels anchored at ``min(points) - voxel_size / 2`` as in Open3D's
    ``PointCloud.voxel_down_sample`` (output order differs from Open3D's; the metrics do not depend on it).

    Args:
        points: ``[N, 3]``. Returns ``[M, 3]`` float64, M <= N.
    """
    points = np.asarray(points, dtype=np.float64)
    if len(points) == 0:
        return points.reshape(0, 3)
    origin = points.min(axis=0) - voxel_size * 0.5
    voxel = np.floor((points - origin) / voxel_size).astype(np.int64)
    dims = voxel.max(axis=0) + 1
    if float(np.prod(dims.astype(np.float64))) >= 2.0 ** 62:
        raise Saf3rError(f"voxel size {voxel_size} is too small for a cloud this large ({dims} voxels per axis)")
    key = (voxel[:, 0] * dims[1] + voxel[:, 1]) * dims[2] + voxel[:, 2]  # one integer per voxel: a fast 1-D unique
    _, inverse, counts = np.unique(key, return_inverse=True, return_counts=True)
    sums = np.stack([np.bincount(inverse, weights=points[:, axis], minlength=len(counts)) for axis in range(3)], 1)
    return sums / counts[:, None]


def nearest_distances(reference: np.ndarray, query: np.ndarray) -> np.ndarray:
    """``[M]`` distance from each ``query`` point to its nearest ``reference`` point (KD-tree, exact)."""
    from scipy.spatial import KDTree

    distances, _ = KDTree(reference).query(query, workers=-1)
    return np.asarray(distances).reshape(-1)


def reconstruction_metrics(pred_points: np.ndarray, gt_points: np.ndarray, threshold: float = 0.05,
                           down_sample: float | None = None) -> dict[str, float]:
    """DA3-Bench ``evaluate_3d_reconstruction`` on point arrays ``[N, 3]`` and ``[M, 3]``.

    Returns:
        ``acc``, ``comp``, ``overall`` (Chamfer as DA3-Bench reports it: ``(acc + comp) / 2``), ``precision``,
        ``recall``, ``fscore``; ``inf`` / 0 when either cloud is empty, as the reference does.
    """
    if down_sample is not None and down_sample > 0:
        pred_points, gt_points = voxel_down_sample(pred_points, down_sample), voxel_down_sample(gt_points,
                                                                                                down_sample)
    pred_points, gt_points = np.asarray(pred_points, np.float64), np.asarray(gt_points, np.float64)
    if len(pred_points) == 0 or len(gt_points) == 0:
        return {"acc": float("inf"), "comp": float("inf"), "overall": float("inf"), "precision": 0.0,
                "recall": 0.0, "fscore": 0.0}
    to_gt = nearest_distances(gt_points, pred_points)
    to_pred = nearest_distances(pred_points, gt_points)
    acc, comp = float(np.mean(to_gt)), float(np.mean(to_pred))
    precision, recall = float(np.mean(to_gt < threshold)), float(np.mean(to_pred < threshold))
    fscore = 2 * precision * recall / (precision + recall) if precision + recall > 0 else 0.0
    return {"acc": acc, "comp": comp, "overall": (acc + comp) / 2, "precision": precision, "recall": recall,
            "fscore": fscore}


def align_scale_by_bbox(source: np.ndarray, target: np.ndarray) -> tuple[np.ndarray, float]:
    """FastVGGT ``align_point_clouds_scale``: scale ``source`` about its bounding-box centre by the ratio of the
    bounding-box diagonals and move that centre onto the target's. Returns ``(moved [N, 3], scale)``."""
    src_lo, src_hi = source.min(axis=0), source.max(axis=0)
    dst_lo, dst_hi = target.min(axis=0), target.max(axis=0)
    src_diag = float(np.linalg.norm(src_hi - src_lo))
    scale = float(np.linalg.norm(dst_hi - dst_lo)) / src_diag if src_diag >= 1e-8 else 1.0
    return (source - (src_hi + src_lo) / 2) * scale + (dst_hi + dst_lo) / 2, scale


def chamfer_distance_fastvggt(pred_points: np.ndarray, gt_points: np.ndarray, max_dist: float = 0.5,
                              voxel_size: float = 0.05, max_points: int = 100_000, seed: int = 0) -> float:
    """ScanNet Chamfer distance as FastVGGT / SAF3R compute it: each cloud randomly subsampled to ``max_points``
    (the reference does not seed this; saf3r uses ``seed``), voxel down-sampled (5 cm), nearest-neighbour
    distances both ways clipped at ``max_dist``, ``CD = mean(pred→gt) + mean(gt→pred)``."""
    rng = np.random.default_rng(seed)
    clouds = []
    for points in (pred_points, gt_points):
        if len(points) > max_points:
            points = points[rng.choice(len(points), max_points, replace=False)]
        clouds.append(voxel_down_sample(points, voxel_size))
    pred, gt = clouds
    d_pred = np.clip(nearest_distances(gt, pred), 0, max_dist)
    d_gt = np.clip(nearest_distances(pred, gt), 0, max_dist)
    return float(np.mean(d_pred) + np.mean(d_gt))


# ---- depth ------------------------------------------------------------------------------------------------------
def depth_metrics(pred_depth: np.ndarray, gt_depth: np.ndarray, valid: np.ndarray | None = None) -> dict[str, float]:
    """``abs_rel`` and ``delta_1.25`` of ``[S, H, W]`` depth after one median scale for the whole sequence
    (the video-depth setting of CUT3R / Pi3 with median alignment). ``valid`` defaults to finite positive
    ground truth and prediction."""
    pred, gt = np.asarray(pred_depth, np.float64), np.asarray(gt_depth, np.float64)
    mask = np.isfinite(gt) & (gt > 0) & np.isfinite(pred) & (pred > 0)
    if valid is not None:
        mask &= valid
    if not mask.any():
        raise Saf3rError("depth metrics: no pixel has a valid predicted and ground-truth depth")
    p, g = pred[mask], gt[mask]
    p = p * (np.median(g) / np.median(p))
    ratio = np.maximum(p / g, g / p)
    return {"abs_rel": float(np.mean(np.abs(p - g) / g)), "delta_1.25": float(np.mean(ratio < 1.25))}


# ---- one prediction against another (sparse vs dense) ------------------------------------------------------------
def prediction_deviation(test: Prediction, reference: Prediction) -> dict[str, float]:
    """How far ``test`` (e.g. the sparse run) is from ``reference`` (the dense run) of the same frames.

    Returns:
        ``pose_rot_deg`` / ``pose_trans_deg``: mean pairwise RRA / RTA ("vggt" convention) with the reference as
        ground truth (0 for one frame); ``pose_auc30`` likewise; ``depth_abs_rel``: mean ``|d - d_ref| / d_ref``
        over pixels with finite positive depth in both (no rescaling); ``points_rel``: mean distance between
        corresponding world points over the reference's scene scale (median distance to its median point).
    """
    out: dict[str, float] = {}
    if test.num_frames >= 2:
        rot_err, trans_err = relative_pose_errors(test.cam_from_world, reference.cam_from_world)
        out.update(pose_rot_deg=float(np.mean(rot_err)), pose_trans_deg=float(np.mean(trans_err)),
                   pose_auc30=pose_auc(rot_err, trans_err, 30))
    d, d_ref = test.depth.astype(np.float64), reference.depth.astype(np.float64)
    mask = np.isfinite(d) & np.isfinite(d_ref) & (d_ref > 0)
    out["depth_abs_rel"] = float(np.mean(np.abs(d[mask] - d_ref[mask]) / d_ref[mask])) if mask.any() else float("nan")
    p, p_ref = test.world_points.reshape(-1, 3).astype(np.float64), reference.world_points.reshape(-1, 3)
    finite = np.isfinite(p).all(axis=1) & np.isfinite(p_ref).all(axis=1)
    if finite.any():
        p, p_ref = p[finite], p_ref[finite].astype(np.float64)
        scale = float(np.median(np.linalg.norm(p_ref - np.median(p_ref, axis=0), axis=1)))
        out["points_rel"] = float(np.mean(np.linalg.norm(p - p_ref, axis=1)) / max(scale, 1e-12))
    else:
        out["points_rel"] = float("nan")
    return out
