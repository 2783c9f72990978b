"""A memory-lean inference path for DA3 (:func:`lean`): the ViT hands its layer outputs to the heads without keeping
a second copy (upstream keeps raw outputs and features: 4 × 6 GB twice for DA3-Giant at 500 frames), and its MLPs,
where DA3's peak is, run a bounded number of tokens at a time. Why and what was measured: docs/design.md "DA3's
lean path".
"""
from __future__ import annotations

from typing import Any, Callable, Iterable

import torch
from torch import nn

from saf3r_adapters.kit.lean_path import LeanPathHandle


MLP_CHUNK_BYTES = 256 << 20
"""Bytes of one token chunk's widest fp32 MLP activation (DA3-Giant's 8192-wide SwiGLU input projection: 8192
tokens per chunk); inputs with fewer tokens run in one call."""
TOKEN_WISE_MLPS = ("Mlp", "SwiGLUFFN", "SwiGLUFFNFused")
"""DA3's MLP classes: each output row depends on its input row alone, so chunking tokens is exact per row."""


def chunked_mlp_forward(mlp: nn.Module) -> Callable[[torch.Tensor], torch.Tensor]:
    """``forward(x [..., C]) → [..., C_out]``: the module's own forward over chunks of rows of ``x`` (the class's
    forward, so no upstream math is restated); one call when ``x`` has at most one chunk of rows."""
    width = max(m.out_features for m in mlp.modules() if isinstance(m, nn.Linear))
    rows_per_chunk = max(1, MLP_CHUNK_BYTES // (width * 4))
    forward = type(mlp).forward.__get__(mlp)

    def chunked(x: torch.Tensor) -> torch.Tensor:
        rows = x.reshape(-1, x.shape[-1])
        if rows.shape[0] <= rows_per_chunk:
            return forward(x)
        first = forward(rows[:rows_per_chunk])
        out = first.new_empty(rows.shape[0], first.shape[-1])
        out[:rows_per_chunk] = first
        del first
        for start in range(rows_per_chunk, rows.shape[0], rows_per_chunk):
            out[start:start + rows_per_chunk] = forward(rows[start:start + rows_per_chunk])
        return out.view(*x.shape[:-1], out.shape[-1])

    return chunked


class LeanHandle(LeanPathHandle):
    """A live lean path on one DA3 ViT (``net.backbone.pretrained``); ``remove()`` restores it exactly.
    ``keep_layers``: the blocks whose outputs the heads read.

    The features are kept as produced (fp32 under the model's own forward: its heads run with autocast off).
    """

    def __init__(self, vit: nn.Module, keep_layers: Iterable[int]):
        self.keep_layers = tuple(keep_layers)
        super().__init__(vit, {"get_intermediate_layers": self._get_intermediate_layers},
                         owner_name="backbone.pretrained")
        try:
            for block in vit.blocks:
                if type(block.mlp).__name__ in TOKEN_WISE_MLPS and "forward" not in vars(block.mlp):
                    self.override(block.mlp, "forward", chunked_mlp_forward(block.mlp))
        except BaseException:
            self.remove()
            raise

    def _get_intermediate_layers(self, x: torch.Tensor, n=1, export_feat_layers=(), **kwargs):
        """Upstream ``get_intermediate_layers(x [B, S, 3, H, W], n, export_feat_layers)`` →
        ``(((features [B, S, P, C or 2C], camera token [B, S, C or 2C]), ...), aux features)``, the same values;
        each raw layer output is released as soon as its features exist."""
        vit = self._owner  # the ViT (InstanceOverrides' owner)
        outputs, aux = vit._get_intermediate_layers_not_chunked(x, n, export_feat_layers=list(export_feat_layers),
                                                               **kwargs)
        dim, skip = vit.embed_dim, 1 + vit.num_register_tokens
        features, cameras = [], []
        for i in range(len(outputs)):
            camera, raw = outputs[i]
            outputs[i] = None
            cameras.append(camera.clone())  # a view would keep the whole raw output alive
            del camera
            if raw.shape[-1] == dim:
                feature = vit.norm(raw)
            elif raw.shape[-1] == 2 * dim:  # [frame-local, global]: only the global half is normalized
                feature = torch.cat([raw[..., :dim], vit.norm(raw[..., dim:])], dim=-1)
            else:
                raise ValueError(f"DA3 lean path: layer output of width {raw.shape[-1]}, expected {dim} or {2 * dim}")
            del raw
            features.append(feature[..., skip:, :])
        aux = [vit.norm(out)[..., skip:, :] for out in aux]
        self.note_kept(features)
        return tuple(zip(features, cameras)), aux

    def describe(self, frame_counts: Iterable[int], image_hw: tuple[int, int]) -> dict[str, Any]:
        """What a benchmark records of this lean path: ``keep_layers`` (the ViT blocks the heads read) and per frame
        count the fp32 bytes of one raw layer output ``[1, S, 1+P, 2C]``, which is no longer kept next to its
        features."""
        vit = self._owner  # the ViT (InstanceOverrides' owner)
        tokens = (image_hw[0] // vit.patch_size) * (image_hw[1] // vit.patch_size) + 1 + vit.num_register_tokens
        return {"keep_layers": list(self.keep_layers), "keeps": "normalized layer outputs only (no raw copy)",
                "dtype": "as produced",
                "layer_output_bytes_fp32": {str(s): s * tokens * 2 * vit.embed_dim * 4 for s in frame_counts}}

    def __repr__(self):
        return f"<DA3 LeanHandle, {'active' if self.active else 'removed'}>"


def lean(backbone: nn.Module) -> LeanHandle:
    """Switch the lean path on for a DA3 backbone (``net.backbone``, a ``DinoV2``: its ViT ``pretrained`` and the
    ``out_layers`` the heads read)."""
    return LeanHandle(backbone.pretrained, backbone.out_layers)
