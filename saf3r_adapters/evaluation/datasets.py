"""Readers for the benchmark layouts the SAF3R paper evaluates on (``7scenes``, ``eth3d``, ``co3d``, ``scannet``) and
how each benchmark scores a scene (:func:`evaluate_scene`). Layouts, frame sampling and scoring: docs/design.md,
"Evaluation datasets".
"""
from __future__ import annotations

import gzip
import json
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Callable

import numpy as np

from saf3r_adapters.evaluation import metrics as M
from saf3r_adapters.core.errors import Saf3rError
from saf3r_adapters.kit.prediction import Prediction, invert_rigid, unproject_depth
from saf3r_adapters.kit.scenes import (ETH3D_FILTER_KEYS, ETH3D_SCENES, parse_colmap_cameras, parse_colmap_images,
                                       uniform_frame_indices)

DATASETS = ("7scenes", "eth3d", "co3d", "scannet")

# DA3-Bench constants (depth_anything_3/utils/constants.py)
SEVENSCENES_SCENES = ("chess", "fire", "heads", "office", "pumpkin", "redkitchen", "stairs")
SEVENSCENES_INTRINSICS = np.array([[585.0, 0, 320.0], [0, 585.0, 240.0], [0, 0, 1]])


@dataclass(frozen=True)
class Protocol:
    """How a benchmark scores a scene (values from DA3-Bench ``constants.py`` and SAF3R's dataset config)."""

    tasks: tuple[str, ...]
    pose_convention: str = "da3"
    eval_threshold: float = 0.05
    """Precision / recall distance (m)."""
    down_sample: float | None = None
    """Voxel size (m) of the down-sampling before the reconstruction metrics."""
    gt_samples: int = 1_000_000
    """Points sampled from a ground-truth mesh."""
    depth_conf_thresh: float = 1.0
    chamfer_max_dist: float = 0.5


PROTOCOLS = {
    "7scenes": Protocol(("pose", "recon"), eval_threshold=0.05, down_sample=4.0 / 512.0),
    "eth3d": Protocol(("pose", "recon"), eval_threshold=0.05 * 5, down_sample=4.0 / 512.0 * 5),
    "co3d": Protocol(("pose",), pose_convention="vggt"),
    "scannet": Protocol(("trajectory", "chamfer")),
}


@dataclass
class Scene:
    """One evaluation scene.

    Attributes:
        cam_from_world: ``[N, 4, 4]`` ground-truth OpenCV camera-from-world.
        intrinsics: ``[N, 3, 3]`` ground-truth intrinsics of the original images, or None.
        valid_mask: ``valid_mask(i)`` → ``[h, w]`` bool mask of frame i's valid ground-truth pixels at the
            original image size, or None where the dataset has none.
        gt_geometry: ground-truth mesh or point cloud (PLY), or None.
        first_pose: ScanNet: the first frame's original camera-to-world (poses are relative to it).
    """

    dataset: str
    name: str
    image_paths: list[Path]
    cam_from_world: np.ndarray
    intrinsics: np.ndarray | None = None
    valid_mask: Callable[[int], np.ndarray | None] = field(default=lambda i: None, repr=False)
    gt_geometry: Path | None = None
    first_pose: np.ndarray | None = None
    category: str | None = None

    def __len__(self):
        return len(self.image_paths)


# ---- readers ----------------------------------------------------------------------------------------------------
def load_scenes(dataset: str, root: str | Path, scenes: list[str] | None = None,
                max_frames: int = 128) -> list[Scene]:
    """The scenes of ``dataset`` found under ``root`` (those in ``scenes`` only, when given), each cut to
    ``max_frames`` uniformly spread frames. Raises :class:`Saf3rError` if the layout is not there."""
    if dataset not in DATASETS:
        raise Saf3rError(f"unknown dataset {dataset!r} (known: {', '.join(DATASETS)})")
    root = Path(root)
    if not root.is_dir():
        raise Saf3rError(f"dataset root {root} is not a directory")
    if max_frames < 2:
        raise Saf3rError(f"--frames must be at least 2 (pose metrics compare frame pairs), got {max_frames}")
    found = _READERS[dataset](root, scenes)
    if not found:
        wanted = f" among {', '.join(scenes)}" if scenes else ""
        raise Saf3rError(f"no {dataset} scene{wanted} found under {root}; expected the layout: "
                         f"{_LAYOUT_HINT[dataset]}")
    return [_subsample(scene, max_frames) for scene in found]


def _subsample(scene: Scene, max_frames: int) -> Scene:
    if len(scene) <= max_frames:
        return scene
    keep = np.asarray(uniform_frame_indices(len(scene), max_frames))
    masks = scene.valid_mask
    return Scene(scene.dataset, scene.name, [scene.image_paths[i] for i in keep], scene.cam_from_world[keep],
                 None if scene.intrinsics is None else scene.intrinsics[keep],
                 lambda i: masks(int(keep[i])), scene.gt_geometry, scene.first_pose, scene.category)


def _pick(names: list[str], wanted: list[str] | None) -> list[str]:
    return [n for n in names if wanted is None or n in wanted]


def read_7scenes(root: Path, wanted: list[str] | None) -> list[Scene]:
    scenes = []
    for name in _pick(list(SEVENSCENES_SCENES), wanted):
        folder = root / "7Scenes" / name / ("seq-02" if name == "stairs" else "seq-01")
        colors = sorted(folder.glob("frame-*.color.png"))
        colors = [c for c in colors if c.with_name(c.name.replace(".color.png", ".pose.txt")).exists()]
        if not colors:
            continue
        c2w = np.stack([np.loadtxt(c.with_name(c.name.replace(".color.png", ".pose.txt"))) for c in colors])
        depths = [c.with_name(c.name.replace(".color.png", ".depth.png")) for c in colors]
        scenes.append(Scene("7scenes", name, colors, np.linalg.inv(c2w),
                            np.repeat(SEVENSCENES_INTRINSICS[None], len(colors), axis=0),
                            lambda i, depths=depths: _sevenscenes_mask(depths[i]),
                            root / "7Scenes" / "meshes" / f"{name}.ply"))
    return scenes


def _sevenscenes_mask(path: Path) -> np.ndarray | None:
    if not path.exists():
        return None
    from PIL import Image

    depth = np.asarray(Image.open(path)).astype(np.int64)
    return (depth > 0) & (depth != 65535)


def read_eth3d(root: Path, wanted: list[str] | None) -> list[Scene]:
    scenes = []
    for name in _pick(list(ETH3D_SCENES), wanted):
        calib = root / name / "dslr_calibration_jpg"
        if not (calib / "images.txt").exists() or not (calib / "cameras.txt").exists():
            continue
        cameras, images = parse_colmap_cameras(calib / "cameras.txt"), parse_colmap_images(calib / "images.txt")
        paths, poses, intrinsics, sizes = [], [], [], []
        for image_name, (quat_wxyz, trans, camera_id) in images.items():
            if any(image_name.endswith(key) for key in ETH3D_FILTER_KEYS.get(name, ())):
                continue
            path = root / name / "images" / image_name
            if not path.exists() or camera_id not in cameras:
                continue
            (fx, fy, cx, cy), size = cameras[camera_id]
            pose = np.eye(4)
            pose[:3, :3], pose[:3, 3] = quat_wxyz_to_matrix(quat_wxyz), trans
            paths.append(path)
            poses.append(pose)
            intrinsics.append([[fx, 0, cx], [0, fy, cy], [0, 0, 1]])
            sizes.append(size)
        if not paths:
            continue
        scenes.append(Scene("eth3d", name, paths, np.stack(poses), np.asarray(intrinsics, dtype=np.float64),
                            lambda i, paths=paths, sizes=sizes, scene=name: _eth3d_mask(root, scene, paths[i],
                                                                                        sizes[i]),
                            root / name / "combined_mesh.ply"))
    return scenes


def _eth3d_mask(root: Path, scene: str, image: Path, size: tuple[int, int]) -> np.ndarray:
    """DA3-Bench ``ETH3D._load_gt_mask``: valid where the mask is not 1 and the ground-truth depth is neither 0
    nor inf (all valid when the files are absent)."""
    from PIL import Image

    w, h = size
    depth_path = root / scene / "ground_truth_depth" / "dslr_images" / image.name
    mask_path = root / scene / "masks_for_images" / "dslr_images" / image.name.replace(".JPG", ".png")
    depth = np.fromfile(depth_path, dtype=np.float32).reshape(h, w) if depth_path.exists() else np.ones((h, w))
    invalid = np.asarray(Image.open(mask_path).convert("L")) == 1 if mask_path.exists() else np.zeros((h, w), bool)
    return ~invalid & (depth != 0) & np.isfinite(depth)


def quat_wxyz_to_matrix(q: list[float]) -> np.ndarray:
    w, x, y, z = q
    return np.array([[1 - 2 * y * y - 2 * z * z, 2 * x * y - 2 * w * z, 2 * z * x + 2 * w * y],
                     [2 * x * y + 2 * w * z, 1 - 2 * x * x - 2 * z * z, 2 * y * z - 2 * w * x],
                     [2 * z * x - 2 * w * y, 2 * y * z + 2 * w * x, 1 - 2 * x * x - 2 * y * y]])


def pytorch3d_to_opencv(rot: list, trans: list) -> np.ndarray:
    """VGGT ``convert_pt3d_RT_to_opencv``: PyTorch3D world-to-view (row-vector R, x and y flipped) → OpenCV 4×4."""
    rot, trans = np.array(rot, dtype=np.float64), np.array(trans, dtype=np.float64)
    trans[:2] *= -1
    rot[:, :2] *= -1
    pose = np.eye(4)
    pose[:3, :3], pose[:3, 3] = rot.T, trans
    return pose


def read_co3d(root: Path, wanted: list[str] | None) -> list[Scene]:
    """``wanted`` filters categories (``apple``) or sequences (``apple/110_13051_23361``)."""
    scenes = []
    for annotation in sorted((root / "annotations").glob("*_test.jgz")):
        category = annotation.name[: -len("_test.jgz")]
        with gzip.open(annotation, "rt") as f:
            sequences = json.load(f)
        for seq_name in sorted(sequences):
            name = f"{category}/{seq_name}"
            if wanted is not None and category not in wanted and name not in wanted:
                continue
            frames = sequences[seq_name]
            if any(sum(frame["T"]) > 1e5 for frame in frames):
                continue
            scenes.append(Scene("co3d", name, [root / frame["filepath"] for frame in frames],
                                np.stack([pytorch3d_to_opencv(frame["R"], frame["T"]) for frame in frames]),
                                category=category))
    return scenes


def read_scannet(root: Path, wanted: list[str] | None) -> list[Scene]:
    scenes = []
    for folder in sorted(p for p in root.iterdir() if p.is_dir()):
        if wanted is not None and folder.name not in wanted:
            continue
        poses = {}
        for pose_file in (folder / "pose").glob("*.txt"):
            pose = np.loadtxt(pose_file).reshape(4, 4)
            if np.isfinite(pose).all():
                poses[int(pose_file.stem)] = pose
        images = {int(p.stem): p for ext in ("*.jpg", "*.png", "*.jpeg") for p in (folder / "color").glob(ext)}
        frame_ids = sorted(set(poses) & set(images))
        if not frame_ids:
            continue
        c2w = np.stack([poses[i] for i in frame_ids])
        first = c2w[0].copy()
        relative = np.linalg.inv(first) @ c2w
        scenes.append(Scene("scannet", folder.name, [images[i] for i in frame_ids], invert_rigid(relative),
                            gt_geometry=folder / f"{folder.name}_vh_clean_2.ply", first_pose=first))
    return scenes


_READERS = {"7scenes": read_7scenes, "eth3d": read_eth3d, "co3d": read_co3d, "scannet": read_scannet}
_LAYOUT_HINT = {
    "7scenes": "ROOT/7Scenes/<scene>/seq-01/frame-000000.{color.png,pose.txt} (scenes: "
               f"{', '.join(SEVENSCENES_SCENES)})",
    "eth3d": "ROOT/<scene>/dslr_calibration_jpg/{cameras.txt,images.txt} and ROOT/<scene>/images/ (scenes: "
             f"{', '.join(ETH3D_SCENES)})",
    "co3d": "ROOT/annotations/<category>_test.jgz and the image files it names under ROOT",
    "scannet": "ROOT/<scene>/color/<id>.jpg and ROOT/<scene>/pose/<id>.txt",
}


# ---- ground truth geometry -------------------------------------------------------------------------------------
def ground_truth_points(scene: Scene, samples: int, seed: int = 0) -> np.ndarray:
    """``[M, 3]`` ground-truth points: ``samples`` points sampled uniformly on a mesh (seeded), or the vertices of a
    point cloud (ScanNet's ``_vh_clean_2.ply`` is read as its vertices, as FastVGGT does)."""
    import trimesh

    if scene.gt_geometry is None or not scene.gt_geometry.exists():
        raise Saf3rError(f"{scene.dataset} {scene.name}: ground-truth geometry {scene.gt_geometry} not found")
    geometry = trimesh.load(scene.gt_geometry, process=False)
    if scene.dataset != "scannet" and isinstance(geometry, trimesh.Trimesh) and len(geometry.faces):
        points, _ = trimesh.sample.sample_surface(geometry, samples, seed=seed)
        return np.asarray(points, dtype=np.float64)
    return np.asarray(geometry.vertices, dtype=np.float64)


# ---- scoring ---------------------------------------------------------------------------------------------------
def evaluate_scene(scene: Scene, pred: Prediction, gt_samples: int | None = None) -> dict[str, float | np.ndarray]:
    """The benchmark's metrics of one scene (module docstring). Pose-AUC scenes also return the pair errors
    ``_rot_err`` / ``_trans_err`` (arrays, for per-category pooling in :func:`summarize`). ``gt_samples``
    overrides the number of points sampled from a ground-truth mesh (the protocol's 1M by default)."""
    protocol = PROTOCOLS[scene.dataset]
    if gt_samples is not None:
        protocol = replace(protocol, gt_samples=gt_samples)
    if pred.num_frames != len(scene):
        raise Saf3rError(f"{scene.name}: {pred.num_frames} predicted frames for {len(scene)} images")
    out: dict[str, float | np.ndarray] = {}
    if "pose" in protocol.tasks:
        rot_err, trans_err = M.relative_pose_errors(pred.cam_from_world, scene.cam_from_world,
                                                    protocol.pose_convention)
        out.update(M.auc_from_errors(rot_err, trans_err), _rot_err=rot_err, _trans_err=trans_err)
    if "recon" in protocol.tasks:
        out.update(_recon_unposed(scene, pred, protocol))
    if "trajectory" in protocol.tasks:
        out.update(M.trajectory_errors(pred.cam_from_world, scene.cam_from_world))
    if "chamfer" in protocol.tasks:
        depth = np.where(pred.conf >= protocol.depth_conf_thresh, pred.depth, np.nan)
        points = unproject_depth(depth, pred.intrinsics, pred.cam_from_world).reshape(-1, 3).astype(np.float64)
        points = points[np.isfinite(points).all(axis=1)]
        if len(points) == 0:
            raise Saf3rError(f"{scene.name}: no predicted depth has confidence >= {protocol.depth_conf_thresh}")
        points = points @ scene.first_pose[:3, :3].T + scene.first_pose[:3, 3]
        gt = ground_truth_points(scene, protocol.gt_samples)
        points, _ = M.align_scale_by_bbox(points, gt)
        out["chamfer"] = M.chamfer_distance_fastvggt(points, gt, max_dist=protocol.chamfer_max_dist)
    return out


def _recon_unposed(scene: Scene, pred: Prediction, protocol: Protocol) -> dict[str, float]:
    rot, trans, scale = M.align_cameras_sim3(pred.cam_from_world, scene.cam_from_world, ransac=True,
                                             random_state=42)
    cams = M.apply_sim3_to_cameras(pred.cam_from_world, rot, trans, scale)
    depth = pred.depth.astype(np.float64) * scale
    valid = np.isfinite(depth) & (depth > 0)
    for i in range(pred.num_frames):
        mask = scene.valid_mask(i)
        if mask is not None:
            valid[i] &= resize_mask(mask, pred.image_hw)
    points = unproject_depth(np.where(valid, depth, 0.0), pred.intrinsics, cams)[valid]
    gt = ground_truth_points(scene, protocol.gt_samples)
    return M.reconstruction_metrics(points, gt, protocol.eval_threshold, protocol.down_sample)


def resize_mask(mask: np.ndarray, hw: tuple[int, int]) -> np.ndarray:
    """A boolean ``[h, w]`` mask resized (nearest neighbour) to the processed image size ``hw``."""
    from PIL import Image

    if mask.shape == tuple(hw):
        return mask
    image = Image.fromarray(mask.astype(np.uint8) * 255).resize((hw[1], hw[0]), Image.Resampling.NEAREST)
    return np.asarray(image) > 127


def summarize(dataset: str, results: dict[str, dict]) -> dict[str, float]:
    """The dataset's headline numbers from per-scene results: the mean over scenes of every metric (DA3-Bench's
    ``mean``); for ``co3d`` the pose AUCs of the pooled pair errors of each category, averaged over categories."""
    if not results:
        return {}
    keys = [k for k in next(iter(results.values())) if not k.startswith("_")]
    summary = {k: float(np.mean([r[k] for r in results.values()])) for k in keys}
    if dataset == "co3d":
        by_category: dict[str, list[dict]] = {}
        for name, r in results.items():
            by_category.setdefault(name.split("/")[0], []).append(r)
        per_category = [M.auc_from_errors(np.concatenate([r["_rot_err"] for r in rs]),
                                          np.concatenate([r["_trans_err"] for r in rs]))
                        for rs in by_category.values()]
        summary.update({k: float(np.mean([c[k] for c in per_category])) for k in per_category[0]})
    return summary
