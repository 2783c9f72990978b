"""Replacement forwards for upstream attention modules: the module's own math with ``attend`` in SDPA's place."""
from __future__ import annotations

from typing import TYPE_CHECKING, Callable

import torch
from torch import nn

if TYPE_CHECKING:  # the core's protocol; the core imports this kit for its default forward
    from saf3r_adapters.core.adapter import Attend


HEAD_CHUNK_BYTES = 256 << 20
"""Bytes of one head chunk's fp32 q (or k): bounds the q/k norm and RoPE intermediates of a patched layer."""


def heads_per_chunk(num_heads: int, tokens: int, head_dim: int, batch: int = 1) -> int:
    """Heads prepared and attended together: as many as keep one chunk's fp32 q within :data:`HEAD_CHUNK_BYTES`
    (at least 1), e.g. 4 of VGGT's 16 heads at 500 frames, all 16 at 100."""
    return max(1, min(num_heads, HEAD_CHUNK_BYTES // max(1, batch * tokens * head_dim * 4)))


def dinov2_attention_forward(attn: nn.Module, attend: Attend, cast_qk_to_v: bool = False,
                             pos_arg: str = "pos") -> Callable:
    """Forward for DINOv2-style attention (VGGT, DA3, π³): ``qkv`` Linear → ``[3, B, H, N, D]``, ``q_norm`` /
    ``k_norm``, optional ``rope(x, pos)``, attention, ``proj``, ``proj_drop``.

    ``cast_qk_to_v`` repeats π³'s ``.to(v.dtype)`` after the norms; ``pos_arg`` names the position argument.
    The returned function has upstream's signature ``forward(x, <pos_arg>=None, **unused)``.

    When ``attend`` takes head chunks (``attend.takes_head_chunks``, saf3r's own patch), the norms, RoPE and
    attention run a chunk of heads at a time (:func:`heads_per_chunk`): the same per-head math, without the
    whole layer's fp32 q and k and their RoPE intermediates alive at once.
    """
    chunked = getattr(attend, "takes_head_chunks", False)

    def forward(x, *args, **kwargs):
        pos = args[0] if args else kwargs.get(pos_arg)
        if attn.training and getattr(attn.attn_drop, "p", 0.0) > 0:
            raise RuntimeError("saf3r-patched attention is for inference; call model.eval() first")
        b, n, c = x.shape
        heads, head_dim = attn.num_heads, c // attn.num_heads
        qkv = attn.qkv(x).reshape(b, n, 3, heads, head_dim).permute(2, 0, 3, 1, 4)
        q_all, k_all, v = qkv.unbind(0)
        rope = getattr(attn, "rope", None)

        def prepare(q, k):
            q, k = attn.q_norm(q), attn.k_norm(k)
            if cast_qk_to_v:
                q, k = q.to(v.dtype), k.to(v.dtype)
            if rope is not None and pos is not None:
                # One at a time, as upstream does: `q, k = rope(q), rope(k)` would keep the normed q alive through
                # k's RoPE, a q-sized fp32 tensor above dense's peak (VGGT's peak is there: 0.4 GiB at 200 frames).
                q = rope(q, pos)
                k = rope(k, pos)
            return q, k

        if not chunked:
            out = attend(*prepare(q_all, k_all), v).transpose(1, 2).reshape(b, n, c)
        else:
            step = heads_per_chunk(heads, n, head_dim, b)
            out = torch.empty(b, n, heads, head_dim, dtype=v.dtype, device=v.device)
            for start in range(0, heads, step):
                chunk = slice(start, min(heads, start + step))
                q, k = prepare(q_all[:, chunk], k_all[:, chunk])
                out[:, :, chunk] = attend(q, k, v[:, chunk], heads=chunk).transpose(1, 2)
                del q, k
            out = out.reshape(b, n, c)
        return attn.proj_drop(attn.proj(out))

    return forward
