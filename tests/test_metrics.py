"""Metrics against the reference code where it is installable (DA3-Bench, evo) and against hand-checked cases."""
import importlib
import math
import sys
import types

import numpy as np
import pytest

from saf3r_adapters import Saf3rError
from saf3r_adapters.evaluation import metrics as M
from saf3r_adapters.kit.prediction import camera_centers, invert_rigid, unproject_depth

pytest.importorskip("scipy", reason="metrics need scipy: pip install scipy")


# ---- helpers ---------------------------------------------------------------------------------------------------
def random_rotations(rng, n):
    from scipy.spatial.transform import Rotation

    return Rotation.random(n, random_state=rng.integers(1 << 31)).as_matrix()


def random_cam_from_world(rng, n, spread=1.0):
    poses = np.tile(np.eye(4), (n, 1, 1))
    poses[:, :3, :3] = random_rotations(rng, n)
    poses[:, :3, 3] = rng.normal(scale=spread, size=(n, 3))
    return poses


def perturb(rng, poses, rot_deg, trans):
    """Poses with small random rotation and translation noise (still rigid)."""
    from scipy.spatial.transform import Rotation

    out = poses.copy()
    noise = Rotation.from_rotvec(rng.normal(size=(len(poses), 3)) * math.radians(rot_deg)).as_matrix()
    out[:, :3, :3] = noise @ poses[:, :3, :3]
    out[:, :3, 3] += rng.normal(scale=trans, size=(len(poses), 3))
    return out


def sim3_moved(poses, rng):
    """The same cameras in another world frame: x ↦ s R x + t."""
    rot, trans, scale = random_rotations(rng, 1)[0], rng.normal(size=3), 2.7
    return M.apply_sim3_to_cameras(poses, rot, trans, scale), (rot, trans, scale)


def rot_z(deg):
    a = math.radians(deg)
    return np.array([[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1]])


def cameras_at(centres, rotations=None):
    """cam_from_world of cameras with world-from-camera rotations ``rotations`` at ``centres``."""
    n = len(centres)
    world_from_cam = np.tile(np.eye(4), (n, 1, 1))
    world_from_cam[:, :3, :3] = np.eye(3) if rotations is None else rotations
    world_from_cam[:, :3, 3] = centres
    return invert_rigid(world_from_cam)


@pytest.fixture(scope="module")
def bench_utils():
    """``depth_anything_3.bench.utils`` (the DA3-Bench reference). It imports open3d at module level, only for
    ``o3d.geometry.PointCloud`` containers when no down-sampling is asked for and for type annotations; where open3d
    is not installed, a stand-in providing exactly that is used for the import."""
    pytest.importorskip("depth_anything_3", reason="reference: pip install depth-anything-3 --no-deps")
    if importlib.util.find_spec("depth_anything_3.bench") is None:
        pytest.skip("this depth-anything-3 wheel has no bench package")
    if importlib.util.find_spec("open3d") is not None:
        return importlib.import_module("depth_anything_3.bench.utils")

    class PointCloud:
        points = np.zeros((0, 3))

    stand_in = types.ModuleType("open3d")
    stand_in.geometry = types.SimpleNamespace(PointCloud=PointCloud, TriangleMesh=object)
    stand_in.utility = types.SimpleNamespace(Vector3dVector=np.asarray)
    stand_in.pipelines = types.SimpleNamespace(integration=types.SimpleNamespace(ScalableTSDFVolume=object))
    sys.modules["open3d"] = stand_in
    try:
        sys.modules.pop("depth_anything_3.bench.utils", None)
        return importlib.import_module("depth_anything_3.bench.utils")
    finally:
        del sys.modules["open3d"]


# ---- pose AUC: DA3-Bench parity -------------------------------------------------------------------------------------
@pytest.mark.parametrize("noise_deg", [0.5, 4.0, 20.0])
def test_da3_pose_auc_matches_reference(bench_utils, noise_deg):
    import torch

    rng = np.random.default_rng(int(noise_deg * 10))
    gt = random_cam_from_world(rng, 12)
    pred, _ = sim3_moved(perturb(rng, gt, noise_deg, 0.05 * noise_deg), rng)
    ref = bench_utils.compute_pose(torch.from_numpy(pred), torch.from_numpy(gt))
    ours = M.pose_auc_metrics(pred, gt, convention="da3")
    for key in ("auc30", "auc15", "auc05", "auc03"):
        assert ours[key] == pytest.approx(float(ref[key]), abs=1e-6), key

    aligned = lambda p: torch.from_numpy(p) @ bench_utils.closed_form_inverse_se3(torch.from_numpy(p[:1]))  # noqa
    ref_rot, ref_trans = bench_utils.se3_to_relative_pose_error(aligned(pred), aligned(gt), len(gt))
    rot, trans = M.relative_pose_errors(pred, gt, convention="da3")
    np.testing.assert_allclose(rot, ref_rot.numpy(), atol=1e-6)
    np.testing.assert_allclose(trans, ref_trans.numpy(), atol=1e-6)


def test_auc_histogram_matches_reference(bench_utils):
    rng = np.random.default_rng(3)
    rot, trans = rng.uniform(0, 40, 500), rng.uniform(0, 40, 500)
    for tau in (30, 15, 5, 3):
        expected, _ = bench_utils.calculate_auc_np(rot, trans, max_threshold=tau)
        assert M.pose_auc(rot, trans, tau) == pytest.approx(expected, abs=1e-12)


# ---- pose AUC: hand-checked cases ------------------------------------------------------------------------------------
def test_exact_prediction_up_to_sim3_scores_one():
    rng = np.random.default_rng(0)
    gt = random_cam_from_world(rng, 6)
    pred, _ = sim3_moved(gt, rng)
    for convention in ("vggt", "da3"):
        rot, trans = M.relative_pose_errors(pred, gt, convention)
        assert rot.max() < 1e-5 and trans.max() < 1e-5
        assert M.pose_auc_metrics(pred, gt, convention) == {"auc30": 1.0, "auc15": 1.0, "auc05": 1.0, "auc03": 1.0}


def test_vggt_convention_rotated_camera():
    """Camera 2 turned 10.5° about its optical axis, not moved: pairs (0,2), (1,2) have RRA 10.5°, RTA 0 (the
    relative translation R_i (c_2 - c_i) does not change). max errors [0, 10.5, 10.5], i.e. 1° bins 0 and 10 →
    AUC@30 = (10·1/3 + 20·1)/30, AUC@15 = (10/3 + 5)/15, AUC@5 = AUC@3 = 1/3."""
    centres = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 1]])
    gt = cameras_at(centres)
    pred = gt.copy()
    pred[2, :3, :3] = rot_z(10.5) @ gt[2, :3, :3]  # rotation in camera coordinates
    pred[2, :3, 3] = rot_z(10.5) @ gt[2, :3, 3]  # the centre -Rᵀt stays
    np.testing.assert_allclose(camera_centers(pred), centres, atol=1e-12)
    rot, trans = M.relative_pose_errors(pred, gt, "vggt")
    np.testing.assert_allclose(rot, [0, 10.5, 10.5], atol=1e-5)
    np.testing.assert_allclose(trans, [0, 0, 0], atol=1e-5)
    auc = M.pose_auc_metrics(pred, gt, "vggt")
    assert auc["auc30"] == pytest.approx((10 / 3 + 20) / 30)
    assert auc["auc15"] == pytest.approx((10 / 3 + 5) / 15)
    assert auc["auc05"] == pytest.approx(1 / 3) and auc["auc03"] == pytest.approx(1 / 3)
    # DA3-Bench's order (T_i⁻¹ T_j of camera-from-world) sees the same rotation error but a translation error too
    rot_da3, trans_da3 = M.relative_pose_errors(pred, gt, "da3")
    np.testing.assert_allclose(rot_da3, [0, 10.5, 10.5], atol=1e-5)
    assert trans_da3[1:].min() > 1.0


def test_vggt_convention_moved_camera():
    """Unrotated cameras at x = 0, 1, 2; camera 2 predicted at (2, 2·tan 20.5°, 0): RTA (0,2) = 20.5°,
    (1,2) = atan(2·tan 20.5°) ≈ 36.8°, RRA 0 → AUC@30 = (20·1/3 + 10·2/3)/30."""
    gt = cameras_at(np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0]]))
    pred = cameras_at(np.array([[0.0, 0, 0], [1, 0, 0], [2, 2 * math.tan(math.radians(20.5)), 0]]))
    rot, trans = M.relative_pose_errors(pred, gt, "vggt")
    np.testing.assert_allclose(trans, [0, 20.5, math.degrees(math.atan(2 * math.tan(math.radians(20.5))))], atol=1e-5)
    np.testing.assert_allclose(rot, 0, atol=1e-5)
    assert M.pose_auc(rot, trans, 30) == pytest.approx((20 / 3 + 20 / 3) / 30)


def test_translation_angle_folds_sign_and_flags_nan():
    t = np.array([[1.0, 0, 0], [1, 0, 0], [1, 0, 0]])
    t_pred = np.array([[-1.0, 0, 0], [0, 1, 0], [np.nan, 0, 0]])
    err = M.translation_angle_deg(t, t_pred)
    assert err[0] < 1e-5  # opposite direction counts as the same (ambiguity fold)
    assert err[1] == pytest.approx(90.0)
    assert err[2] > 1e7  # 1e6 rad, as VGGT


def test_pose_metrics_reject_bad_shapes():
    with pytest.raises(Saf3rError, match="at least 2 frames"):
        M.relative_pose_errors(np.eye(4)[None], np.eye(4)[None])
    with pytest.raises(Saf3rError, match="one N"):
        M.relative_pose_errors(np.tile(np.eye(4), (3, 1, 1)), np.tile(np.eye(4), (4, 1, 1)))


# ---- Sim(3) alignment ------------------------------------------------------------------------------------------------
def test_umeyama_recovers_sim3():
    rng = np.random.default_rng(1)
    src = rng.normal(size=(20, 3))
    rot, trans, scale = random_rotations(rng, 1)[0], rng.normal(size=3), 0.37
    r, t, s = M.umeyama(src, scale * src @ rot.T + trans)
    np.testing.assert_allclose(r, rot, atol=1e-10)
    np.testing.assert_allclose(t, trans, atol=1e-10)
    assert s == pytest.approx(scale)
    with pytest.raises(Saf3rError, match="degenerate"):
        M.umeyama(np.zeros((4, 3)), np.zeros((4, 3)))


def test_ransac_alignment_matches_da3_reference():
    pytest.importorskip("evo.core.trajectory", reason="reference needs evo: pip install --no-deps evo==1.34.0")
    from depth_anything_3.utils.pose_align import align_poses_umeyama

    rng = np.random.default_rng(5)
    gt = random_cam_from_world(rng, 16, spread=2.0)
    pred, _ = sim3_moved(perturb(rng, gt, 2.0, 0.05), rng)
    pred[3, :3, 3] += 5.0  # an outlier camera, so RANSAC has something to reject
    for ransac in (False, True):
        r_ref, t_ref, s_ref = align_poses_umeyama(gt.copy(), pred.copy(), ransac=ransac, random_state=42)
        r, t, s = M.align_cameras_sim3(pred, gt, ransac=ransac, random_state=42)
        np.testing.assert_allclose(r, r_ref, atol=1e-6)
        np.testing.assert_allclose(t, t_ref, atol=1e-6)
        assert s == pytest.approx(s_ref, abs=1e-6)


# ---- trajectory errors ---------------------------------------------------------------------------------------------
def test_trajectory_errors_zero_for_sim3_copy():
    rng = np.random.default_rng(2)
    gt = random_cam_from_world(rng, 10)
    pred, _ = sim3_moved(gt, rng)
    errors = M.trajectory_errors(pred, gt)
    assert max(errors.values()) < 1e-6


def test_trajectory_errors_match_evo():
    pytest.importorskip("evo.core.trajectory", reason="reference: pip install --no-deps evo==1.34.0")
    from copy import deepcopy

    from evo.core import lie_algebra, metrics
    from evo.core.trajectory import PoseTrajectory3D
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(4)
    gt = random_cam_from_world(rng, 15, spread=1.5)
    pred, _ = sim3_moved(perturb(rng, gt, 3.0, 0.1), rng)

    def trajectory(cam_from_world):
        c2w = invert_rigid(cam_from_world)
        return PoseTrajectory3D(positions_xyz=c2w[:, :3, 3],
                                orientations_quat_wxyz=Rotation.from_matrix(c2w[:, :3, :3]).as_quat(scalar_first=True),
                                timestamps=np.arange(len(c2w), dtype=float))

    def evo_metric(metric):
        # main_ape.ape / main_rpe.rpe with align=True, correct_scale=True, align_origin=True (evo 1.34.0)
        ref, est = deepcopy(trajectory(gt)), deepcopy(trajectory(pred))
        lie_algebra.sim3(*est.align(ref, correct_scale=True))
        est.align_origin(ref)
        metric.process_data((ref, est))
        return metric.get_statistic(metrics.StatisticsType.rmse)

    rel = metrics.PoseRelation
    expected = {
        "ate": evo_metric(metrics.APE(rel.translation_part)),
        "are": evo_metric(metrics.APE(rel.rotation_angle_deg)),
        "rpe_trans": evo_metric(metrics.RPE(rel.translation_part, 1, metrics.Unit.frames, 0.01, True)),
        "rpe_rot": evo_metric(metrics.RPE(rel.rotation_angle_deg, 1, metrics.Unit.frames, 0.01, True)),
    }
    ours = M.trajectory_errors(pred, gt)
    for key, value in expected.items():
        assert ours[key] == pytest.approx(value, abs=1e-6), key


# ---- reconstruction ----------------------------------------------------------------------------------------------
def test_reconstruction_metrics_match_da3_reference(bench_utils):
    rng = np.random.default_rng(6)
    gt = rng.uniform(-1, 1, size=(3000, 3))
    pred = gt[:2000] + rng.normal(scale=0.03, size=(2000, 3))
    ref = bench_utils.evaluate_3d_reconstruction(pred, gt, threshold=0.05, down_sample=None)
    ours = M.reconstruction_metrics(pred, gt, threshold=0.05)
    for key, value in ref.items():
        assert ours[key] == pytest.approx(value, abs=1e-6), key
    empty = M.reconstruction_metrics(np.zeros((0, 3)), gt)
    assert empty == bench_utils.evaluate_3d_reconstruction(np.zeros((0, 3)), gt)


def test_reconstruction_metrics_with_voxels_match_open3d(bench_utils):
    pytest.importorskip("open3d", reason="voxel down-sampling reference: pip install open3d")
    rng = np.random.default_rng(7)
    gt = rng.uniform(-1, 1, size=(5000, 3))
    pred = gt + rng.normal(scale=0.02, size=gt.shape)
    ref = bench_utils.evaluate_3d_reconstruction(pred, gt, threshold=0.05, down_sample=4 / 512 * 5)
    ours = M.reconstruction_metrics(pred, gt, threshold=0.05, down_sample=4 / 512 * 5)
    for key, value in ref.items():
        assert ours[key] == pytest.approx(value, abs=1e-6), key


def test_reconstruction_metrics_hand_checked():
    grid = np.stack(np.meshgrid(*[np.arange(5.0)] * 3, indexing="ij"), axis=-1).reshape(-1, 3)
    shifted = grid + [0.03, 0, 0]
    m = M.reconstruction_metrics(shifted, grid, threshold=0.05)
    assert m["acc"] == pytest.approx(0.03) and m["comp"] == pytest.approx(0.03) and m["overall"] == pytest.approx(0.03)
    assert m["precision"] == m["recall"] == m["fscore"] == 1.0
    assert M.reconstruction_metrics(shifted, grid, threshold=0.02)["fscore"] == 0.0


def test_voxel_down_sample_means_per_voxel():
    points = np.array([[0.0, 0, 0], [0.2, 0, 0], [1.0, 0, 0], [1.1, 0.1, 0]])
    # voxels of 0.5 anchored at min - 0.25: x in [-0.25, 0.25) → one voxel, [0.75, 1.25) → another
    out = M.voxel_down_sample(points, 0.5)
    np.testing.assert_allclose(sorted(map(tuple, out)), [(0.1, 0, 0), (1.05, 0.05, 0)])


def test_chamfer_fastvggt_clips_distances():
    rng = np.random.default_rng(8)
    gt = rng.uniform(0, 1, size=(2000, 3))
    far = gt + [10.0, 0, 0]
    assert M.chamfer_distance_fastvggt(far, gt, max_dist=0.5) == pytest.approx(1.0)
    assert M.chamfer_distance_fastvggt(gt, gt) == pytest.approx(0.0)
    moved, scale = M.align_scale_by_bbox(gt * 3 + 1, gt)
    assert scale == pytest.approx(1 / 3)
    np.testing.assert_allclose(moved, gt, atol=1e-12)


# ---- depth and deviation ------------------------------------------------------------------------------------------
def test_depth_metrics_are_scale_invariant():
    rng = np.random.default_rng(9)
    gt = rng.uniform(1, 5, size=(2, 8, 8))
    assert M.depth_metrics(gt * 3.0, gt) == {"abs_rel": pytest.approx(0.0), "delta_1.25": 1.0}
    with pytest.raises(Saf3rError, match="no pixel"):
        M.depth_metrics(np.zeros_like(gt), gt)


def test_unproject_depth_round_trip():
    rng = np.random.default_rng(10)
    cams = random_cam_from_world(rng, 2)[:, :3]
    k = np.array([[50.0, 0, 7.5], [0, 40, 5.5], [0, 0, 1]])
    depth = rng.uniform(1, 3, size=(2, 12, 16))
    points = unproject_depth(depth, np.stack([k, k]), cams)
    cam = np.einsum("sij,shwj->shwi", cams[:, :, :3], points) + cams[:, None, None, :, 3]
    np.testing.assert_allclose(cam[..., 2], depth, rtol=1e-5)
    np.testing.assert_allclose(cam[0, 3, 4, 0] / cam[0, 3, 4, 2] * 50 + 7.5, 4.0, atol=1e-4)
