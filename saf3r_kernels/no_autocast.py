"""Products the kernels compute in their inputs' dtype whatever the caller's autocast.

Why: a patched layer runs inside the model's forward, usually under bf16 autocast, which computes ``a @ b`` in bf16
and rounds the result to bf16. Where a kernel casts to fp32 on purpose (q-probe's selection scores, a reference's
attention logits) that rounding would flip Top-K ranks near the cut and round logits before the softmax (q-probe's
scores under bf16 autocast were 1e4 times further from the float64 ones than in fp32). TF32, where a user turns it
on for fp32 matmuls (``torch.set_float32_matmul_precision``), still applies: that is the user's choice of fp32.
"""
from __future__ import annotations

import torch


def matmul(a: torch.Tensor, b: torch.Tensor) -> torch.Tensor:
    """``a @ b`` (``torch.matmul``'s broadcasting) in the inputs' dtype, with autocast off for their device type."""
    device_type = a.device.type
    if not torch.is_autocast_enabled(device_type):
        return a @ b
    with torch.autocast(device_type, enabled=False):
        return a @ b
