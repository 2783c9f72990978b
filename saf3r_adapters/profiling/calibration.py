"""Calibration inputs for the profiler: image folders and ETH3D scenes, sampled and preprocessed per model.

A calibration directory is one of:

- an **image folder**: its images (:data:`saf3r_adapters.kit.image_files.IMAGE_SUFFIXES`), sorted by file name;
- an **ETH3D scene** in the layout the DA3 benchmark reads (``depth_anything_3/bench/datasets/eth3d.py``)::

      <scene>/images/<name>.JPG
      <scene>/dslr_calibration_jpg/images.txt      # COLMAP images.txt: the image order and names

  images in ``images.txt`` order, without the views the benchmark filters as known-bad (``ETH3D_FILTER_KEYS``);
- an **ETH3D root**: a folder of such scenes, in the benchmark's scene order (other scene folders after, sorted).

Each scene is sampled uniformly to at most ``max_frames`` frames as the original SAF3R profiler does
(``np.linspace(0, n - 1, max_frames).astype(int)``: first and last kept, positions rounded down), then preprocessed
with the model's own preprocessing, the adapter's ``preprocess(model, image_paths, resolution) -> (args, kwargs)``.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

from saf3r_adapters.core.errors import Saf3rError
from saf3r_adapters.kit.image_files import IMAGE_SUFFIXES, images_in_folder
from saf3r_adapters.kit.scenes import ETH3D_FILTER_KEYS, ETH3D_SCENES, parse_colmap_images, uniform_frame_indices

ETH3D_POSES = Path("dslr_calibration_jpg") / "images.txt"


@dataclass
class CalibrationScene:
    """One calibration input: ``model(*args, **kwargs)``; ``image_paths`` are the frames it was made from."""

    name: str
    args: tuple
    kwargs: dict = field(default_factory=dict)
    image_paths: list[str] = field(default_factory=list)


# ---- finding and sampling frames ------------------------------------------------------------------------------
list_images = images_in_folder


def uniform_sample(items: Sequence, max_count: int | None) -> list:
    """At most ``max_count`` items evenly spread over ``items``, order kept: the frames
    :func:`~saf3r_adapters.evaluation.datasets.uniform_frame_indices` keeps (the original SAF3R rule)."""
    return [items[i] for i in uniform_frame_indices(len(items), max_count)]


def is_eth3d_scene(path: str | Path) -> bool:
    return (Path(path) / ETH3D_POSES).is_file()


def eth3d_scene_images(scene_dir: str | Path) -> list[Path]:
    """The frames of one ETH3D scene: ``images.txt`` order, filtered like the DA3 benchmark, existing files only."""
    scene_dir = Path(scene_dir)
    drop = ETH3D_FILTER_KEYS.get(scene_dir.name, [])
    paths = [scene_dir / "images" / name for name in parse_colmap_images(scene_dir / ETH3D_POSES)
             if not any(name.endswith(key) for key in drop)]
    return [path for path in paths if path.is_file()]


def find_scenes(dirs: Sequence[str | Path], max_frames: int | None = None) -> list[tuple[str, list[Path]]]:
    """``[(scene name, frame paths)]`` for calibration directories (image folders, ETH3D scenes or roots)."""
    scenes = []
    for d in dirs:
        d = Path(d)
        if not d.is_dir():
            raise Saf3rError(f"calibration directory {d} does not exist")
        if is_eth3d_scene(d):
            found = [(d.name, eth3d_scene_images(d))]
        elif any(is_eth3d_scene(sub) for sub in d.iterdir() if sub.is_dir()):
            subs = {sub.name: sub for sub in d.iterdir() if sub.is_dir() and is_eth3d_scene(sub)}
            order = [s for s in ETH3D_SCENES if s in subs] + sorted(set(subs) - set(ETH3D_SCENES))
            found = [(name, eth3d_scene_images(subs[name])) for name in order]
        else:
            found = [(d.name, list_images(d))]
        for name, paths in found:
            if not paths:
                raise Saf3rError(f"calibration scene {name} ({d}): no images found "
                                 f"(looked for {', '.join(IMAGE_SUFFIXES)})")
            scenes.append((name, uniform_sample(paths, max_frames)))
    return scenes


# ---- preprocessing ----------------------------------------------------------------------------------------------
def scene_inputs(adapter, model, paths: Sequence[str | Path], resolution: int | None = None) -> tuple[tuple, dict]:
    """``(args, kwargs)`` for ``model`` from image files: the adapter's :meth:`~saf3r_adapters.Adapter.preprocess`.

    ``resolution`` overrides the model's default input size (e.g. small inputs for tests). An adapter that does
    not implement ``preprocess`` raises :class:`Saf3rError` naming the method.
    """
    from saf3r_adapters.core.adapter import Adapter

    if type(adapter).preprocess is Adapter.preprocess:
        raise Saf3rError(f"adapter {adapter.name!r} does not implement Adapter.preprocess(model, image_paths, "
                         "resolution), which loads calibration images with the model's own preprocessing")
    return adapter.preprocess(model, [str(p) for p in paths], resolution)


class CalibrationSet(Sequence[CalibrationScene]):
    """Calibration scenes of a model, loaded one at a time when indexed (so that only one scene's images are in
    memory while profiling)."""

    def __init__(self, adapter, model, scenes: Sequence[tuple[str, list[Path]]], resolution: int | None = None,
                 description: str = ""):
        self.adapter, self.model, self.resolution = adapter, model, resolution
        self.scenes = list(scenes)
        self.description = description or f"{len(self.scenes)} scene(s)"

    def __len__(self) -> int:
        return len(self.scenes)

    def __getitem__(self, index):
        if isinstance(index, slice):
            return [self[i] for i in range(*index.indices(len(self)))]
        name, paths = self.scenes[index]
        args, kwargs = scene_inputs(self.adapter, self.model, paths, self.resolution)
        return CalibrationScene(name, args, kwargs, [str(p) for p in paths])


def load_calibration(adapter, model, dirs: Sequence[str | Path], max_frames: int | None = None,
                     resolution: int | None = None) -> CalibrationSet:
    """Calibration scenes for ``model`` from directories (see the module docstring), ready for
    :func:`saf3r_adapters.profile_model`; its ``description`` names the directories, frame limit and frame counts."""
    scenes = find_scenes(dirs, max_frames)
    frames = ", ".join(f"{name}:{len(paths)}" for name, paths in scenes)
    limit = f", at most {max_frames} frames each (uniform)" if max_frames else ""
    size = f", resolution {resolution}" if resolution else ""
    description = f"{len(scenes)} scene(s) from {', '.join(map(str, dirs))}{limit}{size} [{frames}]"
    return CalibrationSet(adapter, model, scenes, resolution, description)
