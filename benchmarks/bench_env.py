"""What the benchmarks record about the machine a run measured on (one rule for every script's JSON), and the
random-init model they run."""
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


def random_model(name: str, device, tiny: bool = False):
    """``(adapter, model, image_hw)``: the random-init model ``name`` (seed 0; the adapter's tiny model of the same
    classes with ``tiny``) in eval mode on ``device``, and the image size the benchmarks run it at (the adapter's
    ``reference_image_hw``; ``tiny_image_hw`` for a tiny model)."""
    import saf3r_adapters as saf3r

    adapter = saf3r.get_registry().adapter_for_model_name(name)
    torch.manual_seed(0)
    model = (adapter.tiny().to(device) if tiny else adapter.build(name, "random", device=device)).eval()
    return adapter, model, adapter.tiny_image_hw if tiny else adapter.reference_image_hw[name]
