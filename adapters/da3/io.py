"""Depth Anything 3 on image files: the official input preprocessing and the output → :class:`Prediction`.

Preprocessing follows ``depth_anything_3.utils.io.input_processor.InputProcessor`` with the API defaults
(``process_res=504``, ``process_res_method="upper_bound_resize"``):

1. load as RGB;
2. resize so the longest side is ``process_res`` (``round`` of the scaled sides, aspect kept; unchanged when the
   longest side already is ``process_res``);
3. resize each side to its nearest multiple of 14 (ties round up);
4. ``ToTensor`` and ImageNet normalization; stack to ``[1, S, 3, H, W]``.

Two differences, both deliberate: resampling uses Pillow's HAMMING filter when shrinking and BICUBIC when enlarging
(DA3 uses OpenCV's INTER_AREA / INTER_CUBIC, which saf3r does not depend on; HAMMING is the Pillow filter closest to
INTER_AREA), so pixel values differ slightly (mean |Δ| 0.6–2.4 of 255 grey levels on the test photos at
process_res 126–700) while sizes do not; and images whose processed sizes differ (e.g. portrait and landscape) are
refused with a message, where DA3 centre-crops every frame to the smallest size with a warning.

Outputs of ``DepthAnything3Net.forward`` (an ``addict.Dict``): ``depth [B, S, H, W]``, ``depth_conf [B, S, H, W]``,
``extrinsics [B, S, 3, 4]`` (OpenCV camera-from-world), ``intrinsics [B, S, 3, 3]``; frames in input order.
"""
from __future__ import annotations

import os
from typing import Any, Sequence

import torch

from saf3r_adapters import Saf3rError
from saf3r_adapters.core.adapter import ResolutionSetting
from saf3r_adapters.kit.imaging import (IMAGENET_MEAN, IMAGENET_STD, first_in_batch, load_rgb, normalize, to_tensor,
                                    to_uint8_rgb)
from saf3r_adapters.kit.prediction import Prediction, unproject_depth

PATCH_SIZE = 14
RESOLUTION = ResolutionSetting("longest image side in pixels (DA3's process_res; sides then rounded to multiples "
                               "of 14)", 504, keeping=lambda height, width: max(height, width))
DEFAULT_PROCESS_RES = RESOLUTION.default


def _bounded_size(width: int, height: int, process_res: int) -> tuple[int, int]:
    """Step 2: longest side ``process_res`` (unchanged if it already is)."""
    longest = max(width, height)
    if longest == process_res:
        return width, height
    scale = process_res / float(longest)
    return max(1, int(round(width * scale))), max(1, int(round(height * scale)))


def _nearest_multiple(x: int) -> int:
    down = (x // PATCH_SIZE) * PATCH_SIZE
    up = down + PATCH_SIZE
    return max(1, up if abs(up - x) <= abs(x - down) else down)


def processed_size(width: int, height: int, process_res: int = DEFAULT_PROCESS_RES) -> tuple[int, int]:
    """``(width, height)`` after steps 2 and 3 of the module docstring."""
    width, height = _bounded_size(width, height, process_res)
    return _nearest_multiple(width), _nearest_multiple(height)


def _resize(image, size: tuple[int, int]):
    from PIL import Image

    if image.size == size:
        return image
    enlarge = size[0] > image.size[0] or size[1] > image.size[1]
    return image.resize(size, Image.Resampling.BICUBIC if enlarge else Image.Resampling.HAMMING)


def preprocess(image_paths: Sequence[str | os.PathLike],
               process_res: int | None = None) -> tuple[tuple[torch.Tensor], dict[str, Any]]:
    """``((x,), {})`` with ``x [1, S, 3, H, W]`` float32, ImageNet-normalized, H and W multiples of 14.

    Args:
        image_paths: S >= 1 image files.
        process_res: the longest side before rounding to multiples of 14 (DA3's ``process_res``; default 504).
    """
    process_res = DEFAULT_PROCESS_RES if process_res is None else int(process_res)
    if process_res < PATCH_SIZE:
        raise Saf3rError(f"DA3 process resolution {process_res} is below the patch size {PATCH_SIZE} "
                         f"(resolution: {RESOLUTION.describe()})")
    if not image_paths:
        raise Saf3rError("no images to preprocess")
    frames, sizes = [], {}
    for path in image_paths:
        image = load_rgb(path)
        image = _resize(image, _bounded_size(*image.size, process_res))
        image = _resize(image, (_nearest_multiple(image.size[0]), _nearest_multiple(image.size[1])))
        sizes.setdefault(image.size, os.fspath(path))
        frames.append(to_tensor(image))
    if len(sizes) > 1:
        listed = ", ".join(f"{w}x{h} (e.g. {os.path.basename(p)})" for (w, h), p in sizes.items())
        raise Saf3rError(f"images differ in size after DA3's resize rule (longest side {process_res}, multiples of "
                         f"{PATCH_SIZE}): {listed}; DA3 needs one size per scene, so use images of one aspect "
                         "ratio (one orientation)")
    return (normalize(torch.stack(frames), IMAGENET_MEAN, IMAGENET_STD)[None],), {}


def predictions(model: torch.nn.Module, outputs: Any, inputs: tuple[tuple, dict]) -> Prediction:
    """:class:`Prediction` of batch element 0 of ``outputs`` (``DepthAnything3Net.forward``); world points are the
    depth unprojected with the predicted cameras, as DA3's own exports do; colours are the un-normalized input."""
    depth, conf = first_in_batch(outputs["depth"]), first_in_batch(outputs["depth_conf"])
    cam_from_world, intrinsics = first_in_batch(outputs["extrinsics"])[:, :3], first_in_batch(outputs["intrinsics"])
    return Prediction(depth=depth, conf=conf, cam_from_world=cam_from_world, intrinsics=intrinsics,
                      world_points=unproject_depth(depth, intrinsics, cam_from_world),
                      images=to_uint8_rgb(inputs[0][0][0], IMAGENET_MEAN, IMAGENET_STD))
