"""`saf3r run` and `saf3r eval` on real image files with DA3-small (random init), every bad input ending with one
clear message and nothing written, and the benchmark readers on tiny datasets written in their layouts."""
import gzip
import json
import os
from pathlib import Path

import numpy as np
import pytest

from saf3r_adapters import Saf3rError
from saf3r_adapters.cli import main
from saf3r_adapters.evaluation.datasets import (evaluate_scene, load_scenes, parse_colmap_images, quat_wxyz_to_matrix,
                                     summarize)
from saf3r_adapters.evaluation.demo_scene import BOX_MAX, BOX_MIN, ROOM_MAX, ROOM_MIN, SPHERE_CENTER, SPHERE_RADIUS
from saf3r_adapters.evaluation.demo_scene import render_demo_scene
from saf3r_adapters.kit.prediction import Prediction, invert_rigid, unproject_depth
import shared_data



def needs_da3():
    pytest.importorskip("depth_anything_3", reason="DA3-small runs need: pip install depth-anything-3 --no-deps")


@pytest.fixture
def kitchen(tmp_path):
    return shared_data.kitchen_photos(tmp_path / "images", 3)


def run_cli(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


# ---- saf3r run -----------------------------------------------------------------------------------------------------
def test_run_writes_exports_and_compares_dense(kitchen, tmp_path, capsys):
    needs_da3()
    import plyfile
    import trimesh

    out = tmp_path / "out"
    code, stdout, _ = run_cli(capsys, "run", "--model", "da3-small", "--images", str(kitchen), "--weights", "random",
                              "--profile", "uniform:stride,stride=4", "--out", str(out), "--process-res", "126",
                              "--compare-dense", "--quiet", "--device", "cpu", "--export", "colmap")
    assert code == 0
    assert "RANDOM INIT (seed 0)" in stdout and "speed-up" in stdout and "sparse vs dense" in stdout
    # both paths warmed by default, on CPU too, on the scene's first two frames
    assert "after 1 untimed warm-up forward(s) on the first 2 frame(s) each" in stdout
    summary = json.loads((out / "summary.json").read_text())
    assert summary["pretrained"] is False and summary["seed"] == 0
    assert summary["run"]["warmup"] == summary["dense"]["warmup"] == 1
    assert summary["run"]["warmup_frames"] == summary["dense"]["warmup_frames"] == 2
    assert summary["images"] == sorted(p.name for p in kitchen.iterdir())
    assert summary["run"]["num_frames"] == 3 and summary["run"]["sparsity"] > 0.3
    assert summary["dense"]["sparsity"] == 0.0 and summary["speedup"] > 0
    assert plyfile.PlyData.read(str(out / "points.ply"))["vertex"].count == summary["exports"]["points"] > 0
    assert "points" in trimesh.load(str(out / "scene.glb")).geometry
    cameras = json.loads((out / "cameras.json").read_text())
    assert max(cameras["width"], cameras["height"]) == 126  # DA3's rule: longest side, multiples of 14
    assert summary["run"]["layout"]["grid"] == [cameras["height"] // 14, cameras["width"] // 14]
    assert len(cameras["images"]) == 3 and np.asarray(cameras["images"][0]["cam_from_world"]).shape == (3, 4)
    assert np.load(out / "depth.npz")["depth"].shape == (3, cameras["height"], cameras["width"])
    assert (out / "dense" / "points.ply").is_file() and (out / "report.png").is_file()
    assert not list(tmp_path.glob(".out.partial-*"))
    import pycolmap

    colmap = pycolmap.Reconstruction(str(out / "colmap"))
    assert colmap.num_images() == 3 and [colmap.images[i + 1].name for i in range(3)] == summary["images"]
    assert summary["exports"]["colmap"]["points3D"] == colmap.num_points3D()
    assert "colmap/:" in stdout and "within 2 px" in stdout


def test_da3_preprocessing_sizes_follow_input_processor(kitchen):
    needs_da3()
    from saf3r_da3.io import preprocess, processed_size

    assert processed_size(640, 480) == (504, 378)  # the 36x27 grid upstream_models.md lists for DA3
    assert processed_size(504, 300) == (504, 294)  # longest side already 504: only the rounding to 14
    assert processed_size(1000, 1000, 126) == (126, 126)
    (x,), kwargs = preprocess(sorted(kitchen.iterdir()), 126)
    assert x.shape[:3] == (1, 3, 3) and x.shape[3] % 14 == 0 and x.shape[4] == 126 and kwargs == {}
    # ImageNet-normalized: a mid-grey pixel maps near zero, the range spans roughly [-2.1, 2.6]
    assert -2.2 < float(x.min()) and float(x.max()) < 2.7


def test_da3_preprocessing_matches_input_processor(kitchen):
    needs_da3()
    pytest.importorskip("cv2", reason="DA3's InputProcessor needs opencv: pip install opencv-python-headless")
    pytest.importorskip("torchvision", reason="DA3's InputProcessor needs torchvision")
    from depth_anything_3.utils.io.input_processor import InputProcessor

    from saf3r_da3.io import preprocess

    paths = sorted(kitchen.iterdir())
    (x,), _ = preprocess(paths, 126)
    reference, _, _ = InputProcessor()([str(p) for p in paths], process_res=126, num_workers=1)
    assert reference.shape == x.shape[1:]
    # resampling filters differ (saf3r_da3.io docstring): measured ~0.9 grey levels here, 0.05 is ~2.9
    assert float((reference - x[0]).abs().mean()) < 0.05


def empty_folder(tmp, kitchen):
    (tmp / "empty").mkdir()
    return tmp / "empty", {}


def mixed_sizes(tmp, kitchen):
    from PIL import Image

    with Image.open(next(kitchen.iterdir())) as image:  # a portrait frame among landscape ones
        image.transpose(Image.Transpose.ROTATE_90).save(kitchen / "zz_portrait.jpg")
    return kitchen, {}


def unreadable_file(tmp, kitchen):
    (kitchen / "broken.jpg").write_bytes(b"not a jpeg")
    return kitchen, {}


def unknown_model(tmp, kitchen):
    return kitchen, {"--model": "no-such-model"}


def profile_for_another_model(tmp, kitchen):
    from saf3r_adapters.core.profile import Profile
    from saf3r_kernels import Dense

    Profile(adapter="vggt", model="vggt", num_heads=16, layers=[[Dense()] * 16] * 24).save(tmp / "vggt.yaml")
    return kitchen, {"--profile": str(tmp / "vggt.yaml")}


BAD_INPUTS = {
    "empty folder": (empty_folder, "no image files"),
    "mixed sizes": (mixed_sizes, "differ in size"),
    "unreadable file": (unreadable_file, "broken.jpg: cannot be read as an image"),
    "unknown model": (unknown_model, "unknown model 'no-such-model'"),
    "profile for another model": (profile_for_another_model, "profile is for adapter 'vggt'"),
}


@pytest.mark.parametrize("case", list(BAD_INPUTS))
def test_bad_inputs_end_with_one_message_and_no_output(case, kitchen, tmp_path, capsys):
    needs_da3()
    make_inputs, message = BAD_INPUTS[case]
    images, overrides = make_inputs(tmp_path, kitchen)
    options = {"--model": "da3-small", "--images": str(images), "--weights": "random", "--profile": "dense",
               "--out": str(tmp_path / "out"), "--process-res": "70", "--device": "cpu", **overrides}
    code, _, stderr = run_cli(capsys, "run", *[x for kv in options.items() for x in kv], "--quiet")
    assert code == 2
    lines = stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("saf3r run: error: ") and message in lines[0], stderr
    assert not (tmp_path / "out").exists()
    assert not list(tmp_path.glob(".out.*"))


def test_existing_output_is_kept_without_overwrite(kitchen, tmp_path, capsys):
    out = tmp_path / "out"
    out.mkdir()
    (out / "keep.txt").write_text("mine")
    code, _, stderr = run_cli(capsys, "run", "--model", "da3-small", "--images", str(kitchen), "--out", str(out),
                              "--weights", "random", "--quiet")
    assert code == 2 and "--overwrite" in stderr
    assert [p.name for p in out.iterdir()] == ["keep.txt"]


# ---- benchmark layouts -----------------------------------------------------------------------------------------------
def demo_mesh():
    """The demo room as a triangle mesh (walls, box, sphere)."""
    import trimesh

    room = trimesh.creation.box(extents=ROOM_MAX - ROOM_MIN)
    box = trimesh.creation.box(extents=BOX_MAX - BOX_MIN)
    box.apply_translation((BOX_MIN + BOX_MAX) / 2)
    sphere = trimesh.creation.icosphere(subdivisions=4, radius=SPHERE_RADIUS)
    sphere.apply_translation(SPHERE_CENTER)
    return trimesh.util.concatenate([room, box, sphere])


@pytest.fixture(scope="module")
def rendered():
    return render_demo_scene(num_views=5, height=56, width=70)


def write_sevenscenes(root: Path, scene) -> None:
    """A 7Scenes ``chess`` scene as DA3-Bench stores it: PNG colour, 16-bit millimetre depth, camera-to-world
    pose text, and the ground-truth mesh."""
    from PIL import Image

    folder = root / "7Scenes" / "chess" / "seq-01"
    folder.mkdir(parents=True)
    for i in range(scene.num_views):
        Image.fromarray(scene.images[i]).save(folder / f"frame-{i:06d}.color.png")
        depth = np.round(scene.depth[i] * 1000).astype(np.uint16)
        depth[0, 0] = 65535  # an invalid pixel, as 7Scenes marks them
        Image.fromarray(depth).save(folder / f"frame-{i:06d}.depth.png")
        np.savetxt(folder / f"frame-{i:06d}.pose.txt", invert_rigid(scene.cam_from_world[i].astype(np.float64)))
    (root / "7Scenes" / "meshes").mkdir()
    demo_mesh().export(root / "7Scenes" / "meshes" / "chess.ply")


def exact_prediction(scene, cam_from_world=None):
    cams = scene.cam_from_world if cam_from_world is None else cam_from_world
    return Prediction(depth=scene.depth, conf=np.full_like(scene.depth, 2.0), cam_from_world=cams[:, :3],
                      intrinsics=scene.intrinsics, world_points=unproject_depth(scene.depth, scene.intrinsics, cams),
                      images=scene.images)


def test_sevenscenes_layout_and_scoring(rendered, tmp_path):
    write_sevenscenes(tmp_path, rendered)
    (scene,) = load_scenes("7scenes", tmp_path)
    assert scene.name == "chess" and len(scene) == 5
    np.testing.assert_allclose(scene.cam_from_world[:, :3], rendered.cam_from_world, atol=1e-6)
    mask = scene.valid_mask(0)
    assert mask.shape == (56, 70) and not mask[0, 0] and mask.mean() > 0.99
    assert len(load_scenes("7scenes", tmp_path, max_frames=3)[0]) == 3
    scores = evaluate_scene(scene, exact_prediction(rendered), gt_samples=100_000)
    assert scores["auc30"] == scores["auc03"] == 1.0
    # depth points lie on the mesh; 100k samples on ~74 m² of surface are ~3 cm apart, so NN distances ~1.5 cm
    assert scores["acc"] < 0.02 and scores["precision"] > 0.99
    assert 0 < scores["recall"] < 1  # the views see only part of the room
    with pytest.raises(Saf3rError, match="no 7scenes scene"):
        load_scenes("7scenes", tmp_path / "7Scenes")


def test_eth3d_layout(tmp_path):
    rng = np.random.default_rng(0)
    calib = tmp_path / "courtyard" / "dslr_calibration_jpg"
    calib.mkdir(parents=True)
    (tmp_path / "courtyard" / "images" / "dslr_images").mkdir(parents=True)
    (calib / "cameras.txt").write_text("# Camera list\n# id model w h params\n# Number of cameras: 1\n"
                                       "0 THIN_PRISM_FISHEYE 6048 4032 3411.4 3410.2 3041.3 2014.1 0.1 0.2\n")
    lines = ["# Image list with two lines of data per image:", "#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, ...",
             "#   POINTS2D[] as (X, Y, POINT3D_ID)", "# Number of images: 3"]
    quats = rng.normal(size=(3, 4))
    quats /= np.linalg.norm(quats, axis=1, keepdims=True)
    for i, q in enumerate(quats):
        name = f"dslr_images/DSC_{i:04d}.JPG"
        (tmp_path / "courtyard" / "images" / name).write_bytes(b"")
        lines += [f"{i} {' '.join(map(str, q))} {i} 0.5 -1 0 {name}", "" if i == 1 else "10.0 20.0 -1"]
    (calib / "images.txt").write_text("\n".join(lines) + "\n")
    assert list(parse_colmap_images(calib / "images.txt")) == [f"dslr_images/DSC_{i:04d}.JPG" for i in range(3)]
    (scene,) = load_scenes("eth3d", tmp_path)
    assert [p.name for p in scene.image_paths] == ["DSC_0000.JPG", "DSC_0001.JPG", "DSC_0002.JPG"]
    np.testing.assert_allclose(scene.cam_from_world[1, :3, :3], quat_wxyz_to_matrix(quats[1]))
    np.testing.assert_allclose(scene.cam_from_world[2, :3, 3], [2, 0.5, -1])
    np.testing.assert_allclose(scene.intrinsics[0], [[3411.4, 0, 3041.3], [0, 3410.2, 2014.1], [0, 0, 1]])
    assert scene.valid_mask(0).shape == (4032, 6048)


def test_co3d_layout(rendered, tmp_path):
    """Annotations hold PyTorch3D R, T; the reader turns them into the OpenCV poses they came from."""
    cams = rendered.cam_from_world.astype(np.float64)
    frames = [{"filepath": f"apple/seq_a/images/frame{i:06d}.jpg",
               "R": (cams[i, :, :3].T @ np.diag([-1.0, -1, 1])).tolist(),
               "T": (cams[i, :, 3] * [-1, -1, 1]).tolist()} for i in range(len(cams))]
    (tmp_path / "annotations").mkdir()
    with gzip.open(tmp_path / "annotations" / "apple_test.jgz", "wt") as f:
        json.dump({"seq_a": frames, "seq_far": [{**frames[0], "T": [1e6, 0, 0]}] * 3}, f)
    (scene,) = load_scenes("co3d", tmp_path)
    assert scene.name == "apple/seq_a" and scene.category == "apple"
    np.testing.assert_allclose(scene.cam_from_world[:, :3], cams, atol=1e-12)
    results = {scene.name: evaluate_scene(scene, exact_prediction(rendered))}
    assert summarize("co3d", results)["auc30"] == 1.0


def test_scannet_layout_and_scoring(rendered, tmp_path):
    import trimesh
    from PIL import Image

    folder = tmp_path / "scene0000_00"
    (folder / "color").mkdir(parents=True)
    (folder / "pose").mkdir()
    world_from_cam = invert_rigid(rendered.cam_from_world.astype(np.float64))
    for i in range(rendered.num_views):
        Image.fromarray(rendered.images[i]).save(folder / "color" / f"{i * 10}.jpg")
        np.savetxt(folder / "pose" / f"{i * 10}.txt", world_from_cam[i])
    np.savetxt(folder / "pose" / "50.txt", np.full((4, 4), np.inf))  # invalid poses are skipped
    points = unproject_depth(rendered.depth, rendered.intrinsics, rendered.cam_from_world).reshape(-1, 3)
    trimesh.PointCloud(points).export(folder / "scene0000_00_vh_clean_2.ply")
    (scene,) = load_scenes("scannet", tmp_path)
    assert len(scene) == rendered.num_views
    np.testing.assert_allclose(scene.first_pose, world_from_cam[0])
    np.testing.assert_allclose(invert_rigid(scene.cam_from_world)[0], np.eye(4), atol=1e-9)  # relative to frame 0
    scores = evaluate_scene(scene, exact_prediction(rendered, scene.cam_from_world))
    assert max(scores["ate"], scores["are"], scores["rpe_trans"], scores["rpe_rot"]) < 1e-4
    assert scores["chamfer"] < 0.03


# ---- saf3r eval ----------------------------------------------------------------------------------------------------
def test_eval_prints_dense_and_profile_and_writes_json(rendered, tmp_path, capsys):
    needs_da3()
    write_sevenscenes(tmp_path / "data", rendered)
    out = tmp_path / "eval.json"
    code, stdout, _ = run_cli(capsys, "eval", "--model", "da3-small", "--weights", "random", "--dataset", "7scenes",
                              "--root", str(tmp_path / "data"), "--frames", "4", "--profile",
                              "uniform:stride,stride=2", "--resolution", "70", "--gt-samples", "50000",
                              "--out", str(out), "--quiet",
                              "--device", "cpu")
    assert code == 0
    header = next(line for line in stdout.splitlines() if line.startswith("metric"))
    assert header.split() == ["metric", "dense", "uniform:stride,stride=2", "delta"]
    record = json.loads(out.read_text())
    for run in ("dense", "uniform:stride,stride=2"):
        assert {"auc30", "auc03", "acc", "comp", "overall", "fscore", "seconds"} <= set(record["mean"][run])
        assert list(record["scenes"][run]) == ["chess"]
    assert record["mean"]["uniform:stride,stride=2"]["sparsity"] > 0.1 and record["mean"]["dense"]["sparsity"] == 0
    assert record["frames"] == 4


# ---- one run session ------------------------------------------------------------------------------------------------
def counted(monkeypatch, owner, name: str) -> list:
    """Replace ``owner.name`` by a wrapper that records each call; the returned list grows by one per call."""
    calls, original = [], getattr(owner, name)

    def wrapper(*args, **kwargs):
        calls.append(args)
        return original(*args, **kwargs)

    monkeypatch.setattr(owner, name, wrapper)
    return calls


@pytest.mark.parametrize("profile, building_reads", [("da3-small-stride-0.85", 0), ("uniform:stride,stride=4", 1)])
def test_run_checks_its_profile_once_and_reads_the_sites_once_per_patch(profile, building_reads, kitchen, tmp_path,
                                                                          monkeypatch, capsys):
    """``building_reads``: core's uniform_profile reads the sites to build a uniform profile (a YAML one does not)."""
    needs_da3()
    from saf3r_adapters.cli.commands import run as run_command
    from saf3r_adapters.core.patching import PatchHandle
    from saf3r_adapters.core.profile import Profile
    from saf3r_adapters.core.registry import get_registry

    sorted(kitchen.iterdir())[-1].unlink()  # 2 images
    checks = counted(monkeypatch, Profile, "check_model")
    reads = counted(monkeypatch, type(get_registry().adapter_for_model_name("da3-small")), "global_sites")
    patches = counted(monkeypatch, PatchHandle, "__init__")
    monkeypatch.setattr(run_command, "shows_progress", lambda args: True)  # the progress bars hook the sites too
    code, stdout, _ = run_cli(capsys, "run", "--model", "da3-small", "--images", str(kitchen), "--weights", "random",
                              "--profile", profile, "--out", str(tmp_path / "out"), "--process-res", "70",
                              "--device", "cpu", "--compare-dense", "--quiet")
    assert code == 0 and "sparse vs dense" in stdout
    assert len(patches) == 1  # the sparse run; the dense one runs the unpatched model
    assert len(checks) == 1
    assert len(reads) == len(patches) + building_reads


def test_eval_and_demo_run_through_one_run_session(rendered, tmp_path, monkeypatch, capsys):
    needs_da3()
    from saf3r_adapters.running import inference
    from saf3r_adapters.running.session import RunSession

    loads = counted(monkeypatch, RunSession, "load")
    session_runs = counted(monkeypatch, RunSession, "run")
    model_runs = counted(monkeypatch, inference, "run_model")
    write_sevenscenes(tmp_path / "data", rendered)
    code, _, _ = run_cli(capsys, "eval", "--model", "da3-small", "--weights", "random", "--dataset", "7scenes",
                         "--root", str(tmp_path / "data"), "--frames", "3", "--profile", "uniform:stride,stride=2",
                         "--resolution", "70", "--gt-samples", "1000", "--out", str(tmp_path / "eval.json"),
                         "--quiet", "--device", "cpu")
    assert code == 0
    assert (len(loads), len(session_runs), len(model_runs)) == (1, 2, 2)  # dense and sparse on the one scene
    code, _, _ = run_cli(capsys, "demo", "--out", str(tmp_path / "demo"), "--device", "cpu", "--weights", "random",
                         "--views", "3", "--height", "56", "--width", "70", "--quiet")
    assert code == 0
    assert (len(loads), len(session_runs), len(model_runs)) == (2, 4, 4)


def test_a_run_session_keeps_one_patch_until_the_model_must_run_otherwise(kitchen, monkeypatch):
    needs_da3()
    from saf3r_adapters.core.patching import PatchHandle
    from saf3r_adapters.running.session import RunSession

    def patched_sites(session):
        return [site.path for site in session.adapter.global_sites(session.model) if "forward" in vars(site.module)]

    patches = counted(monkeypatch, PatchHandle, "__init__")
    with RunSession("da3-small", "random", device="cpu", warmup=0) as session:
        session.load()
        profile = session.resolve_profile("uniform:stride,stride=4")
        assert len(patches) == 1 and len(patched_sites(session)) == 4  # checked by patching, before any input
        inputs = session.preprocess(sorted(kitchen.iterdir())[:2], 70)
        first, second = session.run(inputs, profile), session.run(inputs, profile)
        assert len(patches) == 1 and first.stats.sparsity == second.stats.sparsity > 0
        comparison = session.compare_dense(inputs, second)
        assert not patched_sites(session) and comparison.dense.stats.sparsity == 0
        assert comparison.speedup == comparison.dense.stats.seconds / second.stats.seconds
        session.run(inputs, profile)
        assert len(patches) == 2 and patched_sites(session)
        vit = session.model.backbone.pretrained
        assert "get_intermediate_layers" in vars(vit)  # the model's lean path (bitwise outputs, less memory)
    assert not patched_sites(session)  # leaving the block restores the upstream model
    assert "get_intermediate_layers" not in vars(vit)


def test_warm_up_forwards_run_on_the_first_frames_and_the_timed_one_on_all(kitchen):
    """A session's warm-up runs on the scene's first ``warmup_frames`` frames (default 2), then the timed forward on
    every frame; ``None`` warms up on the whole scene; the summary line says which."""
    needs_da3()
    from saf3r_adapters.running import inference
    from saf3r_adapters.running.session import RunSession

    assert inference.DEFAULT_WARMUP_FRAMES == 2
    for warmup_frames, expected, words in ((inference.DEFAULT_WARMUP_FRAMES, [2, 2, 3], "on the first 2 frame(s)"),
                                           (None, [3, 3, 3], "on the whole scene"),
                                           (5, [3, 3, 3], "on the whole scene")):
        kwargs = {} if warmup_frames == inference.DEFAULT_WARMUP_FRAMES else {"warmup_frames": warmup_frames}
        with RunSession("da3-small", "random", device="cpu", warmup=2, **kwargs) as session:
            session.load()
            profile = session.resolve_profile("uniform:stride,stride=4")
            inputs = session.preprocess(sorted(kitchen.iterdir()), 70)
            frames = []
            hook = session.model.register_forward_pre_hook(lambda m, args: frames.append(args[0].shape[1]))
            result = session.run(inputs, profile)
            hook.remove()
        assert frames == expected and result.stats.num_frames == 3 and inputs[0][0].shape[1] == 3
        assert result.stats.warmup == 2 and result.stats.to_dict()["warmup_frames"] == warmup_frames
        assert f"after 2 untimed warm-up forward(s) {words} each" in inference.speedup_line(result.stats,
                                                                                           result.stats)


def test_a_short_warmup_runs_the_kept_keys_on_flash_and_the_timed_forward_on_the_choice(kitchen, monkeypatch):
    """The kept keys' SDPA choice each forward's kernels read: flash in a warm-up on fewer frames than the scene
    (its cuDNN plans would be for shapes the scene never calls), the user's in the timed forward, and the user's in a
    warm-up on the whole scene; the environment as it was afterwards. An unpatched run is left alone."""
    needs_da3()
    from saf3r_kernels import attend as attend_module
    from saf3r_adapters.running.session import RunSession

    forwards = []  # (frames, the choices its kernels read) per forward
    real = attend_module.sparse_sdpa_choice

    def recording():
        if forwards:
            forwards[-1][1].append(real())
        return real()

    monkeypatch.setattr(attend_module, "sparse_sdpa_choice", recording)

    def run(session, profile):
        forwards.clear()
        hook = session.model.register_forward_pre_hook(lambda m, args: forwards.append((args[0].shape[1], [])))
        session.run(session.preprocess(sorted(kitchen.iterdir()), 70), profile)
        hook.remove()

    for user in (None, "per_head", "8bit"):
        if user is None:
            monkeypatch.delenv("SAF3R_SPARSE_SDPA", raising=False)
        else:
            monkeypatch.setenv("SAF3R_SPARSE_SDPA", user)
        chosen = user or "default"
        for warmup_frames, warm in ((2, "8bit" if user == "8bit" else "flash"), (None, chosen), (3, chosen)):
            with RunSession("da3-small", "random", device="cpu", warmup=1, warmup_frames=warmup_frames) as session:
                session.load()
                run(session, session.resolve_profile("uniform:stride,stride=4"))
            assert [(frames, set(read)) for frames, read in forwards] == [
                (2 if warmup_frames == 2 else 3, {warm}), (3, {chosen})], (user, warmup_frames)
            assert os.environ.get("SAF3R_SPARSE_SDPA") == user
    with RunSession("da3-small", "random", device="cpu", warmup=1) as session:  # unpatched: no kept keys
        session.load()
        run(session, None)
    assert [frames for frames, read in forwards] == [2, 3] and not any(read for frames, read in forwards)


@pytest.mark.parametrize("value", ["0", "-1", "two"])
def test_a_bad_warmup_frames_exits_2_and_writes_nothing(kitchen, tmp_path, capsys, value):
    out = tmp_path / "out"
    with pytest.raises(SystemExit) as exit_info:
        main(["run", "--model", "da3-small", "--images", str(kitchen), "--out", str(out), "--warmup-frames", value])
    assert exit_info.value.code == 2
    assert f"--warmup-frames: expected a frame count >= 1 or 'all', got {value!r}" in capsys.readouterr().err
    assert not out.exists()


def test_the_cli_warmup_frames_default_is_the_sessions():
    from saf3r_adapters.cli.common import WARMUP_FRAMES, warmup_frames
    from saf3r_adapters.running.inference import DEFAULT_WARMUP_FRAMES

    assert WARMUP_FRAMES == DEFAULT_WARMUP_FRAMES and warmup_frames("all") is None and warmup_frames("7") == 7
