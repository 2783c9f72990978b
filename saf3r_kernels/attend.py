"""The SDPA call every sparse kernel makes on its kept keys, with the backend choice ``$SAF3R_SPARSE_SDPA``.

Why a choice: a patched layer calls SDPA at many shapes (one per kept-key count and head-run width), and PyTorch's
default cuDNN backend builds an execution plan for every new shape, which a new process pays again at every new S
(BENCHMARKS.md, cold start). The flash and memory-efficient backends plan nothing per shape. An all-dense layer
plan (``dispatch.run_layer``) and the model's own frame attention never come here: they keep torch's default.
"""
from __future__ import annotations

import os

import torch
import torch.nn.functional as F

SPARSE_SDPA_CHOICES = ("default", "flash")
"""``default``: torch picks the backend (cuDNN first on Hopper). ``flash``: flash, then memory-efficient, then math
(the last two where flash does not take the inputs, e.g. fp32 or a head dim over 256)."""


def sparse_sdpa_choice() -> str:
    """``$SAF3R_SPARSE_SDPA``, else ``default``."""
    choice = os.environ.get("SAF3R_SPARSE_SDPA") or SPARSE_SDPA_CHOICES[0]
    if choice not in SPARSE_SDPA_CHOICES:
        raise ValueError(f"SAF3R_SPARSE_SDPA={choice!r}: expected one of {', '.join(SPARSE_SDPA_CHOICES)}")
    return choice


def attend(q: torch.Tensor, k: torch.Tensor, v: torch.Tensor) -> torch.Tensor:
    """``softmax(q kᵀ / √D) v`` for ``q [..., M, D]`` over ``k, v [..., L, D]`` (SDPA's calling convention), under
    :func:`sparse_sdpa_choice`'s backends."""
    if sparse_sdpa_choice() == "default":
        return F.scaled_dot_product_attention(q, k, v)
    from torch.nn.attention import SDPBackend, sdpa_kernel

    with sdpa_kernel([SDPBackend.FLASH_ATTENTION, SDPBackend.EFFICIENT_ATTENTION, SDPBackend.MATH]):
        return F.scaled_dot_product_attention(q, k, v)
