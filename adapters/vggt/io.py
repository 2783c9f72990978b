"""VGGT on image files: the official input preprocessing and the output → :class:`Prediction`.

Preprocessing is ``vggt.utils.load_fn.load_and_preprocess_images(paths, mode="crop")`` (the README's and the demos'
call), redone with Pillow + torch (the upstream function imports torchvision):

1. load; RGBA is composited onto white, then converted to RGB;
2. resize (BICUBIC) to width ``target`` (518) and height ``round(h · target / w / 14) · 14``;
3. ``ToTensor`` (values in [0, 1], no normalization: VGGT normalizes inside ``forward``);
4. centre-crop the height to ``target`` if it is larger (top offset ``(h' - target) // 2``);
5. frames whose sizes still differ are padded with white (1.0) to the largest height and width, centred
   (upstream prints a warning and does the same); stack to ``[1, S, 3, H, W]``.

The result equals the upstream function's bit for bit (checked in tests/test_model_io.py where torchvision is
installed). ``resolution`` replaces the fixed 518 (it must be a multiple of the patch size 14).

Outputs of ``VGGT.forward``: ``pose_enc [B, S, 9]`` (absT_quaR_FoV: OpenCV camera-from-world translation,
quaternion, field of view), ``depth [B, S, H, W, 1]``, ``depth_conf [B, S, H, W]`` (``1 + exp``), ``world_points``
``[B, S, H, W, 3]`` and its conf (the point head); frames in input order, world frame = camera of frame 0. World
points of the :class:`Prediction` are the depth unprojected with the predicted cameras, not the point head: the
VGGT README notes that this "usually leads to more accurate 3D points than point map branch", its demos default
to it, and SAF3R evaluates VGGT with the camera and depth heads only.
"""
from __future__ import annotations

import os
from typing import Any, Sequence

import torch

from saf3r_adapters import Saf3rError
from saf3r_adapters.core.adapter import ResolutionSetting
from saf3r_adapters.kit.imaging import first_in_batch, load_rgb, to_tensor, to_uint8_rgb
from saf3r_adapters.kit.prediction import Prediction, unproject_depth

PATCH_SIZE = 14
RESOLUTION = ResolutionSetting(
    "width in pixels, a multiple of 14 (the height follows the aspect ratio, centre-cropped to at most the width)",
    518, keeping=lambda height, width: max(PATCH_SIZE, round(width / PATCH_SIZE) * PATCH_SIZE))
DEFAULT_TARGET_SIZE = RESOLUTION.default


def processed_size(width: int, height: int, target: int = DEFAULT_TARGET_SIZE) -> tuple[int, int]:
    """``(width, height)`` of the resize in step 2, before the crop of step 4."""
    return target, round(height * (target / width) / PATCH_SIZE) * PATCH_SIZE


def preprocess(image_paths: Sequence[str | os.PathLike],
               target: int | None = None) -> tuple[tuple[torch.Tensor], dict[str, Any]]:
    """``((images,), {})`` with ``images [1, S, 3, H, W]`` float32 in [0, 1], W = ``target``, H <= ``target``,
    both multiples of 14 (module docstring).

    Args:
        image_paths: S >= 1 image files.
        target: the width (and the largest height) of the processed frames; default 518.
    """
    from PIL import Image

    target = DEFAULT_TARGET_SIZE if target is None else int(target)
    if target < PATCH_SIZE or target % PATCH_SIZE:
        raise Saf3rError(f"VGGT resolution {target} is not a positive multiple of the patch size {PATCH_SIZE} "
                         f"(resolution: {RESOLUTION.describe()})")
    if not image_paths:
        raise Saf3rError("no images to preprocess")
    frames = []
    for path in image_paths:
        image = load_rgb(path, alpha_on_white=True)
        size = processed_size(*image.size, target)
        if size[1] < PATCH_SIZE:
            raise Saf3rError(f"{path}: {image.size[0]}x{image.size[1]} is too wide for VGGT's crop rule at width "
                             f"{target} (the height rounds to 0)")
        frame = to_tensor(image.resize(size, Image.Resampling.BICUBIC))
        if size[1] > target:
            top = (size[1] - target) // 2
            frame = frame[:, top:top + target]
        frames.append(frame)
    height, width = max(f.shape[1] for f in frames), max(f.shape[2] for f in frames)
    return (torch.stack([_pad_white(f, height, width) for f in frames])[None],), {}


def _pad_white(frame: torch.Tensor, height: int, width: int) -> torch.Tensor:
    """``[3, h, w]`` → ``[3, height, width]``, padded with 1.0 on both sides (the extra pixel at the bottom/right)."""
    pad_h, pad_w = height - frame.shape[1], width - frame.shape[2]
    if not pad_h and not pad_w:
        return frame
    return torch.nn.functional.pad(frame, (pad_w // 2, pad_w - pad_w // 2, pad_h // 2, pad_h - pad_h // 2),
                                   mode="constant", value=1.0)


def predictions(model: torch.nn.Module, outputs: dict[str, torch.Tensor], inputs: tuple[tuple, dict]) -> Prediction:
    """:class:`Prediction` of batch element 0 of ``outputs`` (``VGGT.forward`` on ``inputs``): cameras from
    ``pose_encoding_to_extri_intri``, depth and its confidence from the depth head, world points the depth
    unprojected (module docstring)."""
    from vggt.utils.pose_enc import pose_encoding_to_extri_intri

    args, kwargs = inputs
    images = args[0] if args else kwargs["images"]
    if images.dim() == 4:  # VGGT.forward also takes [S, 3, H, W]
        images = images[None]
    if "depth" not in outputs:
        raise Saf3rError("VGGT outputs have no depth: the model was built without a depth head")
    extrinsics, intrinsics = pose_encoding_to_extri_intri(outputs["pose_enc"].float(), images.shape[-2:])
    depth = first_in_batch(outputs["depth"])[..., 0]
    cam_from_world, intrinsics = first_in_batch(extrinsics), first_in_batch(intrinsics)
    return Prediction(depth=depth, conf=first_in_batch(outputs["depth_conf"]), cam_from_world=cam_from_world,
                      intrinsics=intrinsics, world_points=unproject_depth(depth, intrinsics, cam_from_world),
                      images=to_uint8_rgb(images[0]))
