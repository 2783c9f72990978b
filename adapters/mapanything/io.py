"""MapAnything on image files: the official input preprocessing and the output → :class:`Prediction`.

Preprocessing is ``mapanything.utils.image.load_images(paths)`` with its defaults (``resize_mode="fixed_mapping"``,
``resolution_set=518``, ``norm_type="dinov2"``), redone with Pillow + torch (the upstream function imports
torchvision and OpenCV):

1. load, apply the EXIF orientation, convert to RGB;
2. one target size for all frames: the entry of ``RESOLUTION_MAPPINGS[resolution_set]`` whose aspect-ratio key is
   closest to the **mean** ``W / H`` of the frames;
3. per frame (``crop_resize_if_necessary``): ``scale = max(target_w / W, target_h / H) + 1e-8``, resize to
   ``floor((W, H) · scale)`` (LANCZOS when shrinking, BICUBIC otherwise), then centre-crop to the target
   (offsets ``(w - target_w) // 2``, ``(h - target_h) // 2``);
4. ``ToTensor`` and the encoder's normalization (``model.encoder.data_norm_type``, "dinov2": ImageNet mean/std);
   one view dict per frame, ``{"img": [1, 3, H, W], "data_norm_type": [norm_type]}``, the input of
   ``MapAnything.forward(views)`` (what ``MapAnything.infer`` passes it for images without other inputs).

The result equals the upstream function's bit for bit (checked in tests/test_model_io.py where torchvision and
OpenCV are installed). ``resolution`` chooses the resolution set: 518 (default) or 504; upstream's 512 set is for
patch-16 encoders.

Outputs of ``MapAnything.forward``: one dict per view with ``pts3d [B, H, W, 3]`` (world frame = camera of view 0),
``pts3d_cam`` (camera frame), ``ray_directions`` (unit rays, camera frame), ``cam_trans [B, 3]`` and
``cam_quats [B, 4]`` (x, y, z, w) of the OpenCV **camera-to-world** pose, ``conf [B, H, W]`` (``1 + exp``), and
the non-ambiguity mask. The :class:`Prediction` takes what ``MapAnything.infer``'s post-processing derives from
them: depth the z of ``pts3d_cam``, intrinsics ``recover_pinhole_intrinsics_from_ray_directions``, cameras from
the quaternion and translation, inverted; world points ``pts3d``. ``infer``'s masks (non-ambiguous pixels, depth
edges) are not applied: saf3r's exports keep pixels by confidence.
"""
from __future__ import annotations

import os
from typing import Any, Sequence

import numpy as np
import torch

from saf3r_adapters import Saf3rError
from saf3r_adapters.core.adapter import ResolutionSetting
from saf3r_adapters.kit.imaging import load_rgb, normalize, to_tensor, to_uint8_rgb
from saf3r_adapters.kit.prediction import Prediction, invert_rigid

RESOLUTION_MAPPINGS = {
    # mapanything/utils/image.py: aspect ratio W/H -> (width, height); every size a multiple of 14.
    518: {1.000: (518, 518), 1.321: (518, 392), 1.542: (518, 336), 1.762: (518, 294), 2.056: (518, 252),
          3.083: (518, 168), 0.757: (392, 518), 0.649: (336, 518), 0.567: (294, 518), 0.486: (252, 518)},
    504: {1.000: (504, 504), 1.333: (504, 378), 1.565: (504, 322), 1.800: (504, 280), 2.118: (504, 238),
          3.273: (504, 154), 0.750: (378, 504), 0.639: (322, 504), 0.556: (280, 504), 0.472: (238, 504)},
}
RESOLUTION = ResolutionSetting(
    f"resolution set ({' or '.join(map(str, RESOLUTION_MAPPINGS))}): the longest side of one fixed size per aspect "
    "ratio", 518)
"""No value keeps an arbitrary image size: the sets hold fixed sizes."""
DEFAULT_RESOLUTION_SET = RESOLUTION.default


def target_size(aspect_ratios: Sequence[float], resolution_set: int = DEFAULT_RESOLUTION_SET) -> tuple[int, int]:
    """``(width, height)`` of every frame (step 2): the mapping entry closest to the mean aspect ratio (the first
    in sorted key order on a tie, as upstream's ``min`` over sorted keys)."""
    mapping = RESOLUTION_MAPPINGS[resolution_set]
    mean = sum(aspect_ratios) / len(aspect_ratios)
    return mapping[min(sorted(mapping), key=lambda key: abs(key - mean))]


def _resize_and_crop(image, size: tuple[int, int]):
    """Step 3 (``crop_resize_if_necessary`` without intrinsics)."""
    from PIL import Image

    scale = max(np.array(size) / image.size) + 1e-8
    resized = tuple(int(v) for v in np.floor(np.array(image.size) * scale).astype(int))
    image = image.resize(resized, Image.Resampling.LANCZOS if scale < 1 else Image.Resampling.BICUBIC)
    left, top = (image.size[0] - size[0]) // 2, (image.size[1] - size[1]) // 2
    return image.crop((left, top, left + size[0], top + size[1]))


def _encoder(model: torch.nn.Module) -> torch.nn.Module:
    encoder = getattr(model, "encoder", None)
    if encoder is None or not hasattr(encoder, "data_norm_type"):
        raise Saf3rError(f"MapAnything preprocessing needs a whole MapAnything model (image encoder and all), not "
                         f"a {type(model).__name__}: the bare multi-view transformer takes encoder features")
    return encoder


def preprocess(model: torch.nn.Module, image_paths: Sequence[str | os.PathLike],
               resolution_set: int | None = None) -> tuple[tuple[list[dict[str, Any]]], dict[str, Any]]:
    """``((views,), {})``: one dict per frame, ``{"img": [1, 3, H, W] float32 normalized for model's encoder,
    "data_norm_type": [norm_type]}``, all frames one size (module docstring).

    Args:
        model: the ``MapAnything`` the views are for (its encoder's normalization and patch size).
        image_paths: S >= 1 image files.
        resolution_set: 518 (default) or 504.
    """
    from uniception.models.encoders.image_normalizations import IMAGE_NORMALIZATION_DICT

    encoder = _encoder(model)
    resolution_set = DEFAULT_RESOLUTION_SET if resolution_set is None else int(resolution_set)
    if resolution_set not in RESOLUTION_MAPPINGS:
        raise Saf3rError(f"MapAnything resolution {resolution_set}: the resolution sets with sizes in multiples of 14 "
                         f"are {', '.join(map(str, RESOLUTION_MAPPINGS))} (resolution: {RESOLUTION.describe()})")
    if not image_paths:
        raise Saf3rError("no images to preprocess")
    images = [load_rgb(path, exif_transpose=True) for path in image_paths]
    size = target_size([image.size[0] / image.size[1] for image in images], resolution_set)
    if size[0] % encoder.patch_size or size[1] % encoder.patch_size:
        raise Saf3rError(f"MapAnything resolution set {resolution_set} gives {size[0]}x{size[1]}, not a multiple of "
                         f"the encoder's patch size {encoder.patch_size}")
    norm = IMAGE_NORMALIZATION_DICT[encoder.data_norm_type]
    views = [{"img": normalize(to_tensor(_resize_and_crop(image, size)), norm.mean, norm.std)[None],
              "data_norm_type": [encoder.data_norm_type]} for image in images]
    return (views,), {}


def predictions(model: torch.nn.Module, outputs: list[dict[str, torch.Tensor]],
                inputs: tuple[tuple, dict]) -> Prediction:
    """:class:`Prediction` of batch element 0 of ``outputs`` (``MapAnything.forward`` on ``inputs``; module
    docstring)."""
    from mapanything.utils.geometry import (quaternion_to_rotation_matrix,
                                            recover_pinhole_intrinsics_from_ray_directions)
    from uniception.models.encoders.image_normalizations import IMAGE_NORMALIZATION_DICT

    args, kwargs = inputs
    views = args[0] if args else kwargs["views"]

    def stacked(key: str) -> torch.Tensor:  # [S, ...] of batch element 0 of every view
        return torch.stack([view[key][0].detach().float() for view in outputs])

    cam_to_world = np.tile(np.eye(4), (len(outputs), 1, 1))
    cam_to_world[:, :3, :3] = quaternion_to_rotation_matrix(stacked("cam_quats")).cpu().numpy()
    cam_to_world[:, :3, 3] = stacked("cam_trans").cpu().numpy()
    intrinsics = recover_pinhole_intrinsics_from_ray_directions(stacked("ray_directions"))
    norm = IMAGE_NORMALIZATION_DICT[views[0]["data_norm_type"][0]]
    images = torch.cat([view["img"][:1] for view in views])
    return Prediction(depth=stacked("pts3d_cam")[..., 2].cpu().numpy(), conf=stacked("conf").cpu().numpy(),
                      cam_from_world=invert_rigid(cam_to_world)[:, :3].astype(np.float32),
                      intrinsics=intrinsics.cpu().numpy(), world_points=stacked("pts3d").cpu().numpy(),
                      images=to_uint8_rgb(images, norm.mean, norm.std))
