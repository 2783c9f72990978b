"""Image files → model input → :class:`Prediction` for VGGT, π³ and MapAnything
(``saf3r_{vggt,pi3,mapanything}.io``).

- preprocessing: the upstream loaders' sizes, and bit-for-bit equality with them where their torchvision / OpenCV
  are importable (e.g. ``PYTHONPATH=/work/upstream/ma-site``);
- output conventions on synthetic outputs of known geometry: cameras (camera-to-world inverted, quaternions,
  VGGT's pose encoding), intrinsics (fitted to rays), depth, world points;
- each tiny random-init model through ``run_model`` (a consistent, finite prediction; exports written), through
  ``saf3r run --compare-dense`` and through ``saf3r profile`` on the photos (``build`` patched to return the tiny
  model).
"""
import importlib
import json
from pathlib import Path

import numpy as np
import plyfile
import pytest
import torch
from PIL import Image

from saf3r_adapters import Profile, Saf3rError
from saf3r_adapters.running import inference as I
from saf3r_adapters.cli import main as cli_main
from saf3r_adapters.running.exports import EXPORT_FILES, export_prediction
from saf3r_adapters.kit.imaging import IMAGENET_MEAN, IMAGENET_STD, normalize
from saf3r_adapters.kit.prediction import invert_rigid, unproject_depth
from saf3r_mapanything.adapter import MapAnythingAdapter
from saf3r_pi3.adapter import Pi3Adapter
from saf3r_vggt.adapter import VGGTAdapter
import shared_data

pytestmark = pytest.mark.filterwarnings("ignore:`torch.cuda.amp.autocast:FutureWarning")


def needs(module: str, hint: str):
    """Skip unless ``module`` imports (an upstream package, or an upstream module with torchvision / OpenCV)."""
    try:
        return importlib.import_module(module)
    except (ImportError, RuntimeError) as exc:  # RuntimeError: a torchvision built for another torch
        pytest.skip(f"{module} does not import ({exc}); install with: {hint}")


VGGT_HINT, PI3_HINT, MA_HINT = VGGTAdapter.install_hint, Pi3Adapter.install_hint, MapAnythingAdapter.install_hint
LOADER_HINT = "pip install torchvision opencv-python-headless (the upstream image loaders need them)"


@pytest.fixture(scope="module")
def kitchen(tmp_path_factory) -> Path:
    return shared_data.kitchen_photos(tmp_path_factory.mktemp("kitchen"), 3)


@pytest.fixture(scope="module")
def mixed(tmp_path_factory) -> Path:
    """Frames of three shapes: landscape 100×75, portrait 40×100, and a half-transparent RGBA 90×60 PNG."""
    folder = tmp_path_factory.mktemp("mixed")
    gen = np.random.default_rng(0)
    for name, (w, h) in (("a.png", (100, 75)), ("b.png", (40, 100))):
        Image.fromarray(gen.integers(0, 256, (h, w, 3), dtype=np.uint8)).save(folder / name)
    rgba = gen.integers(0, 256, (60, 90, 4), dtype=np.uint8)
    rgba[:, :45, 3] = 0  # left half transparent
    Image.fromarray(rgba, "RGBA").save(folder / "c.png")
    return folder


@pytest.fixture(scope="module")
def kitchen_wide(kitchen, tmp_path_factory) -> Path:
    """The photos cropped to 518×158 (aspect 3.3), which MapAnything's 504 set maps to its smallest size, 504×154."""
    folder = tmp_path_factory.mktemp("kitchen_wide")
    for path in images_in(kitchen):
        with Image.open(path) as image:
            image.crop((0, 94, 518, 252)).save(folder / path.name)
    return folder


def images_in(folder: Path) -> list[Path]:
    return sorted(folder.iterdir())


# ---- preprocessing -------------------------------------------------------------------------------------------------
def test_vggt_preprocess_follows_load_and_preprocess_images(kitchen, mixed):
    from saf3r_vggt.io import preprocess, processed_size

    assert processed_size(640, 480) == (518, 392)  # the 37×28 grid upstream_models.md lists for VGGT
    (images,), kwargs = VGGTAdapter().preprocess(None, images_in(kitchen))
    assert images.shape == (1, 3, 3, 350, 518) and images.dtype == torch.float32 and kwargs == {}
    assert 0 <= float(images.min()) and float(images.max()) <= 1  # VGGT normalizes inside forward
    (images,), _ = preprocess(images_in(mixed), 56)
    # a: 56×42, padded with white to 56×56; b: 56×140, centre-cropped to 56; c (RGBA): 56×42, on white
    assert images.shape == (1, 3, 3, 56, 56)
    a, b, c = images[0]
    assert torch.all(a[:, :7] == 1) and torch.all(a[:, -7:] == 1) and not torch.all(a[:, 7:-7] == 1)
    assert torch.all(c[:, 7:-7, :20] == 1)  # the transparent half, well inside it (bicubic blurs the edge)
    with pytest.raises(Saf3rError, match="not a positive multiple of the patch size 14"):
        preprocess(images_in(kitchen), 500)
    with pytest.raises(Saf3rError, match="no images"):
        preprocess([])


def test_vggt_preprocess_equals_upstream(kitchen, mixed):
    needs("vggt", VGGT_HINT)
    load_fn = needs("vggt.utils.load_fn", LOADER_HINT)
    from saf3r_vggt.io import preprocess

    for folder in (kitchen, mixed):
        paths = [str(p) for p in images_in(folder)]
        assert torch.equal(preprocess(paths)[0][0][0], load_fn.load_and_preprocess_images(paths, mode="crop"))


def test_pi3_preprocess_follows_load_images_as_tensor(kitchen, mixed):
    from saf3r_pi3.io import DEFAULT_PIXEL_LIMIT, preprocess, processed_size

    assert processed_size(640, 480) == (574, 434)  # the 41×31 grid upstream_models.md lists for π³
    (images,), kwargs = Pi3Adapter().preprocess(None, images_in(kitchen))
    assert images.shape == (1, 3, 3, 406, 616) and kwargs == {} and 406 * 616 <= DEFAULT_PIXEL_LIMIT
    assert 0 <= float(images.min()) and float(images.max()) <= 1  # π³ normalizes inside forward
    (images,), _ = preprocess(images_in(mixed), 20_000)
    assert images.shape == (1, 3, 3, 112, 168)  # every frame takes the first image's size (100×75 → 168×112)
    with pytest.raises(Saf3rError, match="below one 14x14 patch"):
        preprocess(images_in(kitchen), 100)


def test_pi3_preprocess_equals_upstream(kitchen, mixed):
    needs("pi3", PI3_HINT)
    basic = needs("pi3.utils.basic", LOADER_HINT)
    from saf3r_pi3.io import preprocess

    for folder in (kitchen, mixed):
        reference = basic.load_images_as_tensor(str(folder), verbose=False)
        assert torch.equal(preprocess(images_in(folder))[0][0][0], reference)


class EncoderStandIn(torch.nn.Module):
    """What MapAnything preprocessing reads from a model: ``encoder.data_norm_type`` and ``encoder.patch_size``."""

    def __init__(self):
        super().__init__()
        self.encoder = torch.nn.Module()
        self.encoder.data_norm_type, self.encoder.patch_size = "dinov2", 14


def test_mapanything_preprocess_follows_load_images(kitchen, mixed):
    from saf3r_mapanything.io import target_size

    assert target_size([640 / 480]) == (518, 392)
    assert target_size([518 / 346]) == (518, 336)  # 1.497: closest to the 3:2 entry (1.542)
    # importing uniception's encoders package (the normalizations live there) needs timm
    needs("uniception.models.encoders.image_normalizations", f"{MA_HINT} (and timm)")
    from saf3r_mapanything.io import preprocess

    (views,), kwargs = MapAnythingAdapter().preprocess(EncoderStandIn(), images_in(kitchen))
    assert len(views) == 3 and kwargs == {}
    assert all(v["img"].shape == (1, 3, 336, 518) and v["data_norm_type"] == ["dinov2"] for v in views)
    assert float(views[0]["img"].min()) < 0  # ImageNet-normalized (DINOv2)
    (views,), _ = preprocess(EncoderStandIn(), images_in(mixed), 504)
    # mean aspect ratio (1.333 + 0.4 + 1.5) / 3 = 1.078: the square entry
    assert {tuple(v["img"].shape[-2:]) for v in views} == {(504, 504)}
    with pytest.raises(Saf3rError, match="resolution sets with sizes in multiples of 14 are 518, 504"):
        preprocess(EncoderStandIn(), images_in(kitchen), 512)
    with pytest.raises(Saf3rError, match="needs a whole MapAnything model"):
        preprocess(MapAnythingAdapter().tiny(), images_in(kitchen))


def test_mapanything_preprocess_equals_upstream(kitchen, mixed):
    image = needs("mapanything.utils.image", f"{MA_HINT} (and its dependencies) and {LOADER_HINT}")
    from saf3r_mapanything.io import preprocess

    for folder, resolution_set in ((kitchen, 518), (mixed, 504)):
        paths = [str(p) for p in images_in(folder)]
        (views,), _ = preprocess(EncoderStandIn(), paths, resolution_set)
        reference = image.load_images(paths, resolution_set=resolution_set)
        assert [v["data_norm_type"] for v in views] == [r["data_norm_type"] for r in reference]
        for view, ref in zip(views, reference):
            assert torch.equal(view["img"], ref["img"])


def test_every_model_name_has_a_hub_id():
    for adapter in (VGGTAdapter(), Pi3Adapter(), MapAnythingAdapter()):
        assert set(adapter.hub_ids) == set(adapter.model_names)


# ---- output conventions on synthetic geometry ----------------------------------------------------------------------
def synthetic_scene(num_frames=2, height=6, width=8):
    """Known geometry: intrinsics (principal point at the image centre, as VGGT encodes it), random OpenCV
    camera-to-world poses, positive depth; camera and world points of every pixel."""
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(1)
    intrinsics = np.array([[9.0, 0, width / 2], [0, 11.0, height / 2], [0, 0, 1]])
    rotations = Rotation.random(num_frames, random_state=1)
    cam_to_world = np.tile(np.eye(4), (num_frames, 1, 1))
    cam_to_world[:, :3, :3], cam_to_world[:, :3, 3] = rotations.as_matrix(), rng.normal(size=(num_frames, 3))
    depth = rng.uniform(1, 3, (num_frames, height, width))
    v, u = np.meshgrid(np.arange(height), np.arange(width), indexing="ij")
    pixels = np.stack([u, v, np.ones_like(u)], axis=-1).astype(np.float64)
    cam_points = depth[..., None] * (pixels @ np.linalg.inv(intrinsics).T)
    world = np.einsum("sij,shwj->shwi", cam_to_world[:, :3, :3], cam_points) + cam_to_world[:, None, None, :3, 3]
    return dict(K=intrinsics, cam_to_world=cam_to_world, quats_xyzw=rotations.as_quat(), depth=depth,
                cam_points=cam_points, world=world)


def batch(array) -> torch.Tensor:
    return torch.tensor(np.array(array), dtype=torch.float32)[None]


def assert_geometry(pred, scene, atol=1e-4):
    np.testing.assert_allclose(pred.depth, scene["depth"], atol=atol)
    np.testing.assert_allclose(pred.cam_from_world, invert_rigid(scene["cam_to_world"])[:, :3], atol=atol)
    np.testing.assert_allclose(pred.intrinsics, np.broadcast_to(scene["K"], pred.intrinsics.shape), rtol=1e-4)
    np.testing.assert_allclose(pred.world_points, scene["world"], atol=1e-3)
    np.testing.assert_allclose(unproject_depth(pred.depth, pred.intrinsics, pred.cam_from_world), pred.world_points,
                               atol=1e-3)


def test_vggt_predictions_decode_the_pose_and_unproject_the_depth():
    needs("vggt", VGGT_HINT)
    from vggt.utils.geometry import unproject_depth_map_to_point_map
    from vggt.utils.pose_enc import extri_intri_to_pose_encoding

    scene = synthetic_scene()
    s, h, w = scene["depth"].shape
    extrinsics = invert_rigid(scene["cam_to_world"])[:, :3]
    pose_enc = extri_intri_to_pose_encoding(batch(extrinsics), batch(np.broadcast_to(scene["K"], (s, 3, 3))), (h, w))
    images = torch.rand(1, s, 3, h, w)
    outputs = {"pose_enc": pose_enc, "depth": batch(scene["depth"][..., None]),
               "depth_conf": 1 + torch.rand(1, s, h, w),
               "world_points": torch.zeros(1, s, h, w, 3)}  # the point head: not what the prediction takes
    pred = VGGTAdapter().predictions(None, outputs, ((images,), {}))
    assert_geometry(pred, scene)
    expected = unproject_depth_map_to_point_map(pred.depth[..., None], pred.cam_from_world, pred.intrinsics)
    np.testing.assert_allclose(pred.world_points, expected, atol=1e-5)  # VGGT's own unprojection
    assert np.array_equal(pred.conf, outputs["depth_conf"][0].numpy())
    assert np.array_equal(pred.images, (images[0] * 255).round().to(torch.uint8).permute(0, 2, 3, 1).numpy())


def test_pi3_predictions_invert_the_camera_poses_and_fit_intrinsics():
    needs("pi3", PI3_HINT)
    scene = synthetic_scene()
    s, h, w = scene["depth"].shape
    logits = torch.randn(1, s, h, w, 1)
    outputs = {"local_points": batch(scene["cam_points"]), "points": batch(scene["world"]), "conf": logits,
               "camera_poses": batch(scene["cam_to_world"])}
    pred = Pi3Adapter().predictions(None, outputs, ((torch.rand(1, s, 3, h, w),), {}))
    assert_geometry(pred, scene)
    assert np.array_equal(pred.conf, logits[0, ..., 0].numpy())  # logits, as SAF3R's evaluation reads them


def test_mapanything_predictions_convert_quaternions_and_rays():
    needs("mapanything.utils.geometry", MA_HINT)
    needs("uniception.models.encoders.image_normalizations", f"{MA_HINT} (and timm)")
    scene = synthetic_scene()
    s, h, w = scene["depth"].shape
    rays = scene["cam_points"] / np.linalg.norm(scene["cam_points"], axis=-1, keepdims=True)
    outputs = [{"pts3d": batch(scene["world"][i]), "pts3d_cam": batch(scene["cam_points"][i]),
                "ray_directions": batch(rays[i]), "cam_trans": batch(scene["cam_to_world"][i, :3, 3]),
                "cam_quats": batch(scene["quats_xyzw"][i]), "conf": 1 + torch.rand(1, h, w)} for i in range(s)]
    rgb = torch.rand(s, 3, h, w)
    views = [{"img": normalize(rgb[i], IMAGENET_MEAN, IMAGENET_STD)[None], "data_norm_type": ["dinov2"]}
             for i in range(s)]
    pred = MapAnythingAdapter().predictions(None, outputs, ((views,), {}))
    assert_geometry(pred, scene)
    assert np.abs(pred.images.astype(int) - (rgb * 255).round().permute(0, 2, 3, 1).numpy()).max() <= 1


# ---- the tiny models -------------------------------------------------------------------------------------------------
def tiny_vggt(adapter):
    """A random camera head predicts fields of view ``relu(noise)``, often exactly 0 (an infinite focal length):
    make each of its 4 refinement steps add 0.25 rad, i.e. 1 rad, so that the intrinsics are finite."""
    model = adapter.tiny()
    fc2 = model.camera_head.pose_branch.fc2
    with torch.no_grad():
        fc2.weight[7:] = 0
        fc2.bias[7:] = 0.25
    return model


def tiny_mapanything(adapter):
    needs("mapanything.models.mapanything.model", MA_HINT)
    from saf3r_mapanything.adapter import tiny_mapanything

    return tiny_mapanything()


TINY = {  # model name: (adapter class, upstream module, install hint, tiny model, --resolution, processed H×W)
    "vggt": (VGGTAdapter, "vggt", VGGT_HINT, tiny_vggt, 112, (70, 112)),
    "pi3": (Pi3Adapter, "pi3", PI3_HINT, lambda adapter: adapter.tiny(), 20_000, (112, 168)),
    "mapanything": (MapAnythingAdapter, "mapanything", MA_HINT, tiny_mapanything, 504, (154, 504)),
}


def tiny_model(name):
    adapter_class, module, hint, build, _, _ = TINY[name]
    needs(module, hint)
    torch.manual_seed(0)
    return adapter_class(), build(adapter_class())


@pytest.mark.parametrize("name", list(TINY))
def test_tiny_model_prediction_is_consistent_and_exports(name, kitchen, kitchen_wide, tmp_path):
    adapter, model = tiny_model(name)
    kitchen = kitchen_wide if name == "mapanything" else kitchen
    resolution, (height, width) = TINY[name][4:]
    inputs = adapter.preprocess(model, images_in(kitchen), resolution)
    result = I.run_model(adapter, model, inputs, None)
    pred, layout = result.prediction, result.stats.layout
    assert pred.num_frames == 3 and pred.image_hw == (height, width)
    assert layout.num_frames == 3 and layout.grid == (height // 14, width // 14)
    for field in ("depth", "conf", "cam_from_world", "intrinsics", "world_points"):
        assert np.isfinite(getattr(pred, field)).all(), field
    rotations = pred.cam_from_world[:, :, :3]
    np.testing.assert_allclose(rotations @ rotations.transpose(0, 2, 1), np.broadcast_to(np.eye(3), (3, 3, 3)),
                               atol=1e-4)
    if name == "vggt":  # world points: the depth branch, unprojected
        expected = unproject_depth(pred.depth, pred.intrinsics, pred.cam_from_world)
    else:  # world points: the model's own; in each camera their z is the depth
        cam = np.einsum("sij,shwj->shwi", rotations, pred.world_points) + pred.cam_from_world[:, None, None, :, 3]
        np.testing.assert_allclose(cam[..., 2], pred.depth, rtol=1e-3, atol=1e-3 * np.abs(pred.depth).max())
        expected = pred.world_points
    np.testing.assert_allclose(pred.world_points, expected, rtol=1e-5)
    kept = export_prediction(tmp_path, pred, [p.name for p in images_in(kitchen)])
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(EXPORT_FILES.values())
    assert plyfile.PlyData.read(str(tmp_path / EXPORT_FILES["ply"]))["vertex"].count == kept["points"]
    # exports keep pixels in front of the camera; a random MapAnything's rays may all point backwards
    assert kept["points"] > 0 or (name == "mapanything" and not (pred.depth > 0).any())


@pytest.mark.parametrize("name", list(TINY))
def test_saf3r_run_compare_dense_with_the_tiny_model(name, kitchen, kitchen_wide, tmp_path, monkeypatch, capsys):
    adapter_class, _, _, build, resolution, (height, width) = TINY[name]
    kitchen = kitchen_wide if name == "mapanything" else kitchen
    tiny_model(name)  # skips without the upstream package
    monkeypatch.setattr(adapter_class, "build", lambda self, model_name, weights, device="cpu": build(self))
    out = tmp_path / "out"
    code = cli_main(["run", "--model", name, "--weights", "random", "--images", str(kitchen), "--out", str(out),
                     "--resolution", str(resolution), "--profile", "uniform:stride,stride=2", "--compare-dense",
                     "--quiet", "--device", "cpu"])
    stdout = capsys.readouterr().out
    assert code == 0, stdout
    summary = json.loads((out / "summary.json").read_text())
    assert summary["run"]["layout"]["grid"] == [height // 14, width // 14] and summary["run"]["sparsity"] > 0
    assert all(np.isfinite(value) for value in summary["deviation"].values())
    for folder in (out, out / "dense"):
        depth = np.load(folder / "depth.npz")
        assert depth["depth"].shape == (3, height, width) and np.isfinite(depth["intrinsics"]).all()
    assert (out / "report.png").is_file() and "sparse vs dense" in stdout


@pytest.mark.parametrize("name", list(TINY))
def test_saf3r_profile_calibrates_the_tiny_model_on_photos(name, kitchen, kitchen_wide, tmp_path, monkeypatch,
                                                          capsys):
    adapter_class, _, _, build, resolution, (height, width) = TINY[name]
    tiny_model(name)  # skips without the upstream package
    monkeypatch.setattr(adapter_class, "build", lambda self, model_name, weights, device="cpu": build(self))
    calib = kitchen_wide if name == "mapanything" else kitchen
    out = tmp_path / "profile.yaml"
    code = cli_main(["profile", "--model", name, "--weights", "random", "--calib", str(calib), "--resolution",
                     str(resolution), "--sparsity", "0.5", "--out", str(out), "--no-progress"])
    assert code == 0, capsys.readouterr().err
    search = Profile.load(out).search
    assert search["calibration"]["scenes"] == [calib.name] and search["sparsity"] >= 0.5
    assert search["layout"]["grid"] == [height // 14, width // 14]
