"""π³ on image files: the official input preprocessing and the output → :class:`Prediction`.

Preprocessing is ``pi3.utils.basic.load_images_as_tensor`` (the README's call, ``PIXEL_LIMIT=255000``), redone with
Pillow + torch (the upstream function imports torchvision and OpenCV):

1. load as RGB;
2. one target size for all frames, from the **first** image ``W × H``: ``scale = sqrt(limit / (W·H))``,
   ``k = round(W·scale / 14)``, ``m = round(H·scale / 14)``; while ``14k · 14m > limit``, decrement ``k`` if
   ``k / m`` exceeds the aspect ratio ``W / H``, else ``m``; the size is ``(14·max(1, k), 14·max(1, m))``;
3. every frame resized (LANCZOS) to that size, aspect ratio not kept for frames shaped unlike the first;
4. ``ToTensor`` (values in [0, 1]: π³ normalizes inside ``forward``); stack to ``[1, S, 3, H, W]``.

The result equals the upstream function's bit for bit (checked in tests/test_model_io.py where torchvision and
OpenCV are installed). ``resolution`` replaces ``PIXEL_LIMIT`` (pixels per frame).

Outputs of ``Pi3.forward`` (frames in input order): ``local_points [B, N, H, W, 3]`` (camera frame,
``(x·z, y·z, z)``), ``points [B, N, H, W, 3]`` (``camera_poses @ local_points``, world frame),
``conf [B, N, H, W, 1]`` (logits; the README: ``sigmoid`` gives the probability) and ``camera_poses [B, N, 4, 4]``
— OpenCV **camera-to-world**, as ``points = camera_poses · local_points`` in ``Pi3.forward`` shows. π³ predicts no
intrinsics: they are fitted to the local points' rays with π³'s own
``pi3.utils.geometry.recover_intrinsic_from_rays_d`` (least squares of ``u = fx·x/z + cx`` and
``v = fy·y/z + cy`` over all pixels, principal point free), as SAF3R's evaluation also fits them by least squares. ``conf`` stays in logits, as SAF3R's evaluation uses it (its ScanNet
confidence threshold 1.0 applies to them).
"""
from __future__ import annotations

import math
import os
from typing import Any, Sequence

import torch

from saf3r_adapters import Saf3rError
from saf3r_adapters.core.adapter import ResolutionSetting
from saf3r_adapters.kit.imaging import first_in_batch, load_rgb, to_tensor, to_uint8_rgb
from saf3r_adapters.kit.prediction import Prediction, invert_rigid

PATCH_SIZE = 14
RESOLUTION = ResolutionSetting(
    "pixels per frame at most (π³'s PIXEL_LIMIT; the size follows the first image's aspect ratio, sides multiples "
    "of 14)", 255_000, keeping=lambda height, width: height * width)
DEFAULT_PIXEL_LIMIT = RESOLUTION.default


def processed_size(width: int, height: int, pixel_limit: int = DEFAULT_PIXEL_LIMIT) -> tuple[int, int]:
    """``(width, height)`` of every frame for a first image of ``width × height`` (step 2)."""
    scale = math.sqrt(pixel_limit / (width * height))
    target_w, target_h = width * scale, height * scale
    k, m = round(target_w / PATCH_SIZE), round(target_h / PATCH_SIZE)
    while (k * PATCH_SIZE) * (m * PATCH_SIZE) > pixel_limit:
        if k / m > target_w / target_h:
            k -= 1
        else:
            m -= 1
    return max(1, k) * PATCH_SIZE, max(1, m) * PATCH_SIZE


def preprocess(image_paths: Sequence[str | os.PathLike],
               pixel_limit: int | None = None) -> tuple[tuple[torch.Tensor], dict[str, Any]]:
    """``((imgs,), {})`` with ``imgs [1, S, 3, H, W]`` float32 in [0, 1], H and W multiples of 14, ``H·W`` at most
    ``pixel_limit`` (module docstring).

    Args:
        image_paths: S >= 1 image files.
        pixel_limit: pixels per processed frame at most (π³'s ``PIXEL_LIMIT``); default 255000.
    """
    from PIL import Image

    pixel_limit = DEFAULT_PIXEL_LIMIT if pixel_limit is None else int(pixel_limit)
    if pixel_limit < PATCH_SIZE * PATCH_SIZE:
        raise Saf3rError(f"π³ pixel limit (--resolution) {pixel_limit} is below one {PATCH_SIZE}x{PATCH_SIZE} patch; "
                         f"resolution: {RESOLUTION.describe()}")
    if not image_paths:
        raise Saf3rError("no images to preprocess")
    images = [load_rgb(path) for path in image_paths]
    size = processed_size(*images[0].size, pixel_limit)
    frames = [to_tensor(image.resize(size, Image.Resampling.LANCZOS)) for image in images]
    return (torch.stack(frames)[None],), {}


def predictions(model: torch.nn.Module, outputs: dict[str, torch.Tensor], inputs: tuple[tuple, dict]) -> Prediction:
    """:class:`Prediction` of batch element 0 of ``outputs`` (``Pi3.forward`` on ``inputs``): depth the local points'
    z, cameras the inverse of ``camera_poses``, intrinsics fitted to the local points, world points π³'s own
    ``points`` (module docstring)."""
    from pi3.utils.geometry import recover_intrinsic_from_rays_d

    args, kwargs = inputs
    images = args[0] if args else kwargs["imgs"]
    local_points = outputs["local_points"][0].detach().float()  # [N, H, W, 3]
    intrinsics = recover_intrinsic_from_rays_d(local_points).cpu().numpy()
    cam_from_world = invert_rigid(first_in_batch(outputs["camera_poses"]).astype("float64"))[:, :3]
    return Prediction(depth=local_points[..., 2].cpu().numpy(), conf=first_in_batch(outputs["conf"])[..., 0],
                      cam_from_world=cam_from_world.astype("float32"), intrinsics=intrinsics,
                      world_points=first_in_batch(outputs["points"]), images=to_uint8_rgb(images[0]))
