"""What the benchmarks record about the machine a run measured on (one rule for every script's JSON)."""
from __future__ import annotations

import platform

import torch


def card(device: torch.device) -> dict:
    """``{"card", "memory_bytes", "cuda", "triton"}`` of a CUDA device, ``{"card": "CPU (...)"}`` otherwise."""
    if device.type != "cuda":
        return {"card": f"CPU ({platform.processor() or platform.machine()})"}
    props = torch.cuda.get_device_properties(device)
    try:
        import triton

        triton_version = triton.__version__
    except ImportError:
        triton_version = None
    return {"card": props.name, "memory_bytes": props.total_memory, "cuda": torch.version.cuda,
            "triton": triton_version}
