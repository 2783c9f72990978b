"""Helpers shared by adapters of ViT-based F3R models that take images ``[B, S, 3, H, W]`` (VGGT, π³)."""
from __future__ import annotations

import torch

from saf3r_kernels import TokenLayout

from saf3r_adapters.core.errors import Saf3rError


def images_layout(images: torch.Tensor, patch_size: int, special_before: int, model: str) -> TokenLayout:
    """Token layout of ``images [B, S, 3, H, W]`` for a ViT with ``special_before`` tokens before each frame's
    ``H/patch × W/patch`` patches (VGGT, π³). Raises :class:`Saf3rError` for other shapes."""
    if images.dim() != 5 or images.shape[2] != 3:
        raise Saf3rError(f"{model}: expected images [B, S, 3, H, W], got shape {tuple(images.shape)}")
    height, width = images.shape[-2:]
    if height % patch_size or width % patch_size:
        raise Saf3rError(f"{model}: image size {height}×{width} (H×W) is not a multiple of the patch size "
                         f"{patch_size}; resize or crop to multiples of {patch_size}")
    return TokenLayout(num_frames=images.shape[1], grid=(height // patch_size, width // patch_size),
                       special_before=special_before)


def dinov2_patch_tokens(output, layout: TokenLayout) -> torch.Tensor:
    """``[B, S, P, C]`` patch features from a DINOv2 ``forward_features`` output (``x_norm_patchtokens``
    ``[B·S, P, C]``), or from the ``[B·S, P, C]`` tensor of a plain conv patch embed."""
    tokens = output["x_norm_patchtokens"] if isinstance(output, dict) else output
    return tokens.reshape(-1, layout.num_frames, *tokens.shape[1:])
