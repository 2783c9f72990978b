"""COLMAP export with multi-view tracks on the synthetic demo scene, whose geometry is known exactly: the model
read back through pycolmap, tracks within the stated reprojection threshold, points on the true surfaces, bundle
adjustment not increasing the error, and the `saf3r run --export colmap` options."""
import numpy as np
import pytest

from saf3r_adapters import Saf3rError
from saf3r_adapters.cli import main
from saf3r_adapters.running.colmap_export import COLMAP_PIXEL_OFFSET, build_tracks, bundle_adjust, export_colmap
from saf3r_adapters.evaluation.demo_scene import render_demo_scene
from saf3r_adapters.kit.prediction import Prediction, unproject_depth

pycolmap = pytest.importorskip("pycolmap", reason='COLMAP export needs pycolmap: pip install "saf3r[colmap]"')

VIEWS, HEIGHT, WIDTH = 5, 56, 72
NAMES = [f"view_{i}.png" for i in range(VIEWS)]


def scene_prediction(depth_noise: float = 0.0, pose_noise_deg: float = 0.0, seed: int = 0):
    """The demo scene as a model would give it: exact geometry, or depth scaled per pixel by 1 + N(0, noise) and
    every camera but the first rotated by N(0, pose_noise_deg) about a random axis."""
    scene = render_demo_scene(VIEWS, HEIGHT, WIDTH)
    rng = np.random.default_rng(seed)
    depth = scene.depth * (1 + depth_noise * rng.standard_normal(scene.depth.shape))
    cams = scene.cam_from_world.astype(np.float64).copy()
    for i in range(1, VIEWS):
        axis = rng.standard_normal(3)
        angle = np.radians(pose_noise_deg) * rng.standard_normal()
        k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]]) / np.linalg.norm(axis)
        rot = np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k
        cams[i, :, :3] = rot @ cams[i, :, :3]
    depth, cams = depth.astype(np.float32), cams.astype(np.float32)
    pred = Prediction(depth=depth, conf=np.ones_like(depth), cam_from_world=cams,
                      intrinsics=scene.intrinsics, world_points=unproject_depth(depth, scene.intrinsics, cams),
                      images=scene.images)
    return pred, scene


def point_errors(rec) -> list[np.ndarray]:
    """Per point, per observation: pixels between its keypoint and the point as pycolmap projects it (COLMAP's
    conventions)."""
    errors = []
    for point in rec.points3D.values():
        mine = []
        for element in point.track.elements:
            image = rec.images[element.image_id]
            xy = rec.cameras[image.camera_id].img_from_cam(image.cam_from_world() * point.xyz)
            mine.append(np.linalg.norm(xy - image.points2D[element.point2D_idx].xy))
        errors.append(np.asarray(mine))
    return errors


def observation_errors(rec) -> np.ndarray:
    return np.concatenate(point_errors(rec))


def test_round_trip_through_pycolmap_in_colmap_conventions(tmp_path):
    pred, scene = scene_prediction()
    record = export_colmap(tmp_path, pred, NAMES, max_reproj_px=1.0)
    rec = pycolmap.Reconstruction(str(tmp_path / "colmap"))
    assert rec.num_images() == rec.num_cameras() == VIEWS
    assert record["points3D"] == rec.num_points3D() > 50
    for frame in range(VIEWS):
        image = rec.images[frame + 1]
        assert image.name == NAMES[frame]
        np.testing.assert_allclose(image.cam_from_world().matrix(), scene.cam_from_world[frame], atol=1e-5)
        camera = rec.cameras[image.camera_id]
        k = scene.intrinsics[frame]
        assert camera.model.name == "PINHOLE" and (camera.width, camera.height) == (WIDTH, HEIGHT)
        # COLMAP puts pixel centres at +0.5; saf3r at integers
        np.testing.assert_allclose(camera.params, [k[0, 0], k[1, 1], k[0, 2] + COLMAP_PIXEL_OFFSET,
                                                   k[1, 2] + COLMAP_PIXEL_OFFSET], rtol=1e-6)
    lengths = [point.track.length() for point in rec.points3D.values()]
    assert min(lengths) >= 2 and np.mean(lengths) > 2.0


def test_tracks_are_within_the_threshold_and_on_the_true_surfaces(tmp_path):
    pred, scene = scene_prediction()
    export_colmap(tmp_path, pred, NAMES, max_reproj_px=1.0)
    rec = pycolmap.Reconstruction(str(tmp_path / "colmap"))
    errors = observation_errors(rec)
    assert len(errors) == sum(p.track.length() for p in rec.points3D.values())
    assert errors.max() <= 1.0 and errors.mean() < 0.5  # integer pixels of exact geometry: rounding only
    # each point lies on the rendered surface seen at its keypoints: ground-truth depth there matches its z
    rel = []
    for point in rec.points3D.values():
        for element in point.track.elements:
            image = rec.images[element.image_id]
            z = (image.cam_from_world() * point.xyz)[2]
            u, v = np.rint(image.points2D[element.point2D_idx].xy - COLMAP_PIXEL_OFFSET).astype(int)
            rel.append(abs(z - scene.depth[element.image_id - 1, v, u]) / scene.depth[element.image_id - 1, v, u])
    assert np.median(rel) < 0.01


def test_noisy_geometry_keeps_only_agreeing_views_and_ba_does_not_increase_the_error(tmp_path):
    pred, _ = scene_prediction(depth_noise=0.01, pose_noise_deg=0.3)
    threshold = 2.0
    record = export_colmap(tmp_path, pred, NAMES, max_reproj_px=threshold, ba=True)
    assert record["points3D"] > 50 and record["bundle_adjusted"]
    assert record["mean_reproj_px_after_ba"] <= record["mean_reproj_px"] + 1e-9
    assert record["mean_reproj_px_after_ba"] < 0.9 * record["mean_reproj_px"]  # it does adjust something
    rec = pycolmap.Reconstruction(str(tmp_path / "colmap"))
    # COLMAP's mean reprojection error is the mean over points of each point's mean error
    assert np.mean([e.mean() for e in point_errors(rec)]) == pytest.approx(record["mean_reproj_px_after_ba"], rel=1e-4)

    tracks = build_tracks(pred, max_reproj_px=threshold)
    from saf3r_adapters.running.colmap_export import to_reconstruction

    before = to_reconstruction(pred, NAMES, tracks)
    assert observation_errors(before).max() <= threshold
    error_before = before.compute_mean_reprojection_error()
    bundle_adjust(before)
    assert before.compute_mean_reprojection_error() <= error_before


def test_a_view_with_wrong_geometry_joins_no_track():
    pred, _ = scene_prediction()
    wrong = pred.world_points.copy()
    wrong[2] = wrong[2][::-1, ::-1]  # view 2's points no longer match its pixels
    pred = Prediction(pred.depth, pred.conf, pred.cam_from_world, pred.intrinsics, wrong, pred.images)
    tracks = build_tracks(pred, max_reproj_px=1.0)
    per_view = np.bincount(tracks.obs_frame, minlength=VIEWS)
    assert per_view[2] < 0.05 * np.median(per_view[[0, 1, 3, 4]])


def test_bad_track_parameters_are_one_message():
    pred, _ = scene_prediction()
    with pytest.raises(Saf3rError, match="at least 2 views"):
        build_tracks(pred, min_track_length=1)
    with pytest.raises(Saf3rError, match="max_reproj_px must be > 0"):
        build_tracks(pred, max_reproj_px=0)


def test_ba_without_colmap_export_is_bad_input(tmp_path, capsys):
    code = main(["run", "--model", "da3-small", "--images", str(tmp_path), "--out", str(tmp_path / "out"), "--ba"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and err == ["saf3r run: error: --ba adjusts the COLMAP export: add --export colmap"]
    assert not (tmp_path / "out").exists()
