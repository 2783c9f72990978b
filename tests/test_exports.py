"""Exports are readable back with the libraries users open them with (plyfile, trimesh, json, numpy)."""
import json

import numpy as np
import pytest

from saf3r_adapters.evaluation.demo_scene import render_demo_scene
from saf3r_adapters.running.exports import CAMERA_CONVENTION, confident_points, export_prediction
from saf3r_adapters.kit.prediction import Prediction, unproject_depth

plyfile = pytest.importorskip("plyfile", reason="exports need plyfile: pip install plyfile")
trimesh = pytest.importorskip("trimesh", reason="exports need trimesh: pip install trimesh")


@pytest.fixture(scope="module")
def prediction():
    """The demo scene's ground truth as a prediction, with a confidence that rises left to right."""
    scene = render_demo_scene(num_views=3, height=28, width=42)
    s, h, w = scene.depth.shape
    conf = np.broadcast_to(np.linspace(1, 2, w, dtype=np.float32), (s, h, w)).copy()
    return Prediction(depth=scene.depth, conf=conf, cam_from_world=scene.cam_from_world,
                      intrinsics=scene.intrinsics,
                      world_points=unproject_depth(scene.depth, scene.intrinsics, scene.cam_from_world),
                      images=scene.images)


def test_confident_points_keeps_the_upper_percentiles(prediction):
    cloud = confident_points(prediction, conf_percentile=50)
    assert cloud.conf.min() >= cloud.conf_threshold == pytest.approx(np.percentile(prediction.conf, 50))
    assert len(cloud.points) == int((prediction.conf >= cloud.conf_threshold).sum())
    np.testing.assert_array_equal(np.unique(cloud.frame), [0, 1, 2])
    thinned = confident_points(prediction, conf_percentile=0, max_points=100)
    assert len(thinned.points) == 100


def test_non_finite_pixels_are_dropped(prediction):
    broken = Prediction(**{**prediction.__dict__, "depth": prediction.depth.copy()})
    broken.depth[0, :5] = np.nan
    cloud = confident_points(broken, conf_percentile=0)
    assert len(cloud.points) == broken.depth.size - 5 * broken.depth.shape[2]


def test_exports_read_back(prediction, tmp_path):
    names = [f"view_{i}.png" for i in range(prediction.num_frames)]
    info = export_prediction(tmp_path, prediction, names, conf_percentile=40)
    cloud = confident_points(prediction, conf_percentile=40)

    ply = plyfile.PlyData.read(str(tmp_path / "points.ply"))["vertex"]
    assert ply.count == info["points"] == len(cloud.points)
    np.testing.assert_allclose(np.stack([ply["x"], ply["y"], ply["z"]], axis=1), cloud.points)
    np.testing.assert_array_equal(np.stack([ply["red"], ply["green"], ply["blue"]], axis=1), cloud.colors)
    np.testing.assert_allclose(ply["confidence"], cloud.conf)

    cameras = json.loads((tmp_path / "cameras.json").read_text())
    assert cameras["convention"] == CAMERA_CONVENTION and "x right, y down, z forward" in cameras["convention"]
    assert (cameras["height"], cameras["width"]) == prediction.image_hw
    assert [c["name"] for c in cameras["images"]] == names
    np.testing.assert_allclose([c["cam_from_world"] for c in cameras["images"]], prediction.cam_from_world,
                               rtol=1e-6)
    np.testing.assert_allclose([c["intrinsics"] for c in cameras["images"]], prediction.intrinsics, rtol=1e-6)

    scene = trimesh.load(str(tmp_path / "scene.glb"))
    assert sorted(scene.geometry) == ["camera_000", "camera_001", "camera_002", "points"]
    to_glb = np.asarray(cameras["world_to_glb"])
    np.testing.assert_allclose(scene.geometry["points"].vertices, trimesh.transform_points(cloud.points, to_glb),
                               atol=1e-4)
    assert np.allclose(to_glb[:3, :3], np.diag([1, -1, -1]))  # glTF axes: y up, z backward
    # the frustum apex is the camera centre, moved to glTF axes
    frustum = scene.geometry["camera_001"]
    centre = -prediction.cam_from_world[1, :, :3].T @ prediction.cam_from_world[1, :, 3]
    assert np.min(np.linalg.norm(frustum.vertices - trimesh.transform_points(centre[None], to_glb), axis=1)) < 1e-4

    npz = np.load(tmp_path / "depth.npz")
    np.testing.assert_array_equal(npz["depth"], prediction.depth)
    np.testing.assert_array_equal(npz["conf"], prediction.conf)
    np.testing.assert_array_equal(npz["cam_from_world"], prediction.cam_from_world)
    assert list(npz["names"]) == names


def test_frustums_skip_non_finite_cameras(prediction, tmp_path):
    broken = Prediction(**{**prediction.__dict__, "intrinsics": prediction.intrinsics.copy()})
    broken.intrinsics[2, 0, 0] = 0.0  # fx = 0: the corner rays are not finite
    export_prediction(tmp_path, broken, ["a", "b", "c"])
    assert sorted(trimesh.load(str(tmp_path / "scene.glb")).geometry) == ["camera_000", "camera_001", "points"]
