"""Image files to model tensors and back, with Pillow and torch only: what the adapters' ``preprocess`` and
``predictions`` share.

The upstream loaders (VGGT's ``load_and_preprocess_images``, π³'s ``load_images_as_tensor``, MapAnything's
``load_images``, DA3's ``InputProcessor``) need torchvision and/or OpenCV, which saf3r does not depend on. Their
resize arithmetic differs per model and stays in each adapter's ``io`` module; the steps they have in common are
here: reading a file as RGB, torchvision's ``ToTensor`` and ``Normalize``, and the inverse for colouring exports.
"""
from __future__ import annotations

import os
from typing import Sequence

import numpy as np
import torch

from saf3r_adapters.core.errors import Saf3rError

IMAGENET_MEAN = (0.485, 0.456, 0.406)
IMAGENET_STD = (0.229, 0.224, 0.225)


def load_rgb(path: str | os.PathLike, alpha_on_white: bool = False, exif_transpose: bool = False):
    """The file as an RGB ``PIL.Image``, decoded in full.

    Args:
        path: an image file.
        alpha_on_white: composite an RGBA image onto white before dropping alpha (VGGT's loader); otherwise the
            alpha channel is dropped as ``Image.convert("RGB")`` does.
        exif_transpose: rotate/flip by the EXIF orientation tag first (MapAnything's loader).
    Raises :class:`Saf3rError` naming the file if it cannot be decoded.
    """
    from PIL import Image, ImageOps, UnidentifiedImageError

    try:
        with Image.open(path) as image:
            image.load()
            if exif_transpose:
                image = ImageOps.exif_transpose(image)
            if alpha_on_white and image.mode == "RGBA":
                image = Image.alpha_composite(Image.new("RGBA", image.size, (255, 255, 255, 255)), image)
            return image.convert("RGB")
    except (OSError, UnidentifiedImageError, ValueError) as exc:
        raise Saf3rError(f"{path}: cannot be read as an image ({exc})") from None


def to_tensor(image) -> torch.Tensor:
    """An RGB ``PIL.Image`` as ``[3, H, W]`` float32 in [0, 1] (torchvision's ``ToTensor``: ``uint8 / 255``)."""
    return torch.from_numpy(np.asarray(image, dtype=np.float32) / 255.0).permute(2, 0, 1)


def normalize(images: torch.Tensor, mean: Sequence[float], std: Sequence[float]) -> torch.Tensor:
    """``(images - mean) / std`` per channel, for ``[..., 3, H, W]`` (torchvision's ``Normalize``)."""
    mean_t = torch.as_tensor(mean, dtype=images.dtype, device=images.device).view(3, 1, 1)
    std_t = torch.as_tensor(std, dtype=images.dtype, device=images.device).view(3, 1, 1)
    return (images - mean_t) / std_t


def to_uint8_rgb(images: torch.Tensor, mean: Sequence[float] = (0.0, 0.0, 0.0),
                 std: Sequence[float] = (1.0, 1.0, 1.0)) -> np.ndarray:
    """``[S, 3, H, W]`` model input (normalized with ``mean`` / ``std``; the defaults: values in [0, 1]) →
    ``[S, H, W, 3]`` uint8 RGB, the frames as the model saw them."""
    images = images.detach().float()
    mean_t = torch.as_tensor(mean, dtype=images.dtype, device=images.device).view(3, 1, 1)
    std_t = torch.as_tensor(std, dtype=images.dtype, device=images.device).view(3, 1, 1)
    rgb = ((images * std_t + mean_t).clamp(0, 1) * 255).round().to(torch.uint8)
    return rgb.permute(0, 2, 3, 1).cpu().numpy()


def first_in_batch(tensor: torch.Tensor) -> np.ndarray:
    """Batch element 0 of a model output as float32 numpy (outputs of bf16/fp16 runs are cast)."""
    return tensor[0].detach().float().cpu().numpy()
