"""Pinned host memory for what saf3r parks between global layers (torch's ``cudaHostRegister`` path, set by saf3r),
and for the layout's tensors on their way to the device (:func:`to_device`).

Why: a process's first park allocates the parked DINO index's pinned memory (2–2.5 GB at 500 frames, a power-of-two
block above it). With torch's default, ``cudaHostAlloc``, that took 0.49–0.84 s of a new process's first forward at
500 frames on an H100; with ``malloc``, pages touched by 8 threads, then ``cudaHostRegister``, 0.00–0.19 s, which
brought every model's new process within 1.09× of its warm forward (BENCHMARKS.md, run 18, measured with the setting
in ``PYTORCH_CUDA_ALLOC_CONF``). So the first park of a process turns it on (:func:`use_host_register`), unless the
user's ``PYTORCH_CUDA_ALLOC_CONF`` (or ``PYTORCH_ALLOC_CONF``) already says how pinned memory is allocated, or
``SAF3R_PINNED_HOST_REGISTER=0`` keeps torch's default.
"""
from __future__ import annotations

import os
import warnings

import torch

HOST_REGISTER = "pinned_use_cuda_host_register:True,pinned_num_register_threads:8"
"""The pinned-allocator settings saf3r adds (torch's allocator-config syntax)."""
OPT_OUT = "SAF3R_PINNED_HOST_REGISTER"
"""``0``: leave torch's pinned allocator as it is; ``1`` (the default): :data:`HOST_REGISTER` at the first park."""
CONF_VARIABLES = ("PYTORCH_CUDA_ALLOC_CONF", "PYTORCH_ALLOC_CONF")
_PINNED_KEYS = ("pinned_use_cuda_host_register", "pinned_num_register_threads")

_decided: bool | None = None  # per process: whether saf3r set it (None: not asked yet)


def allocator_conf() -> str | None:
    """The user's allocator settings, from the first of :data:`CONF_VARIABLES` that is set."""
    for name in CONF_VARIABLES:
        if os.environ.get(name):
            return os.environ[name]
    return None


def with_host_register(conf: str | None) -> str:
    """``conf`` with :data:`HOST_REGISTER` appended (the user's own settings kept, and set again with it)."""
    return f"{conf},{HOST_REGISTER}" if conf else HOST_REGISTER


def wanted() -> bool:
    """Whether saf3r should set :data:`HOST_REGISTER`: not opted out, and the user's settings name neither key."""
    choice = os.environ.get(OPT_OUT, "1")
    if choice not in ("0", "1"):
        raise ValueError(f"{OPT_OUT}={choice!r}: expected 0 or 1")
    conf = allocator_conf() or ""
    return choice == "1" and not any(key in conf for key in _PINNED_KEYS)


def use_host_register() -> bool:
    """Set :data:`HOST_REGISTER` once per process where :func:`wanted`; whether it is set by saf3r. A torch that
    refuses the setting warns once and keeps its default (parking works either way, its first call slower)."""
    global _decided
    if _decided is None:
        _decided = wanted() and _apply(with_host_register(allocator_conf()))
    return _decided


def _apply(settings: str) -> bool:
    setter = getattr(torch._C, "_accelerator_setAllocatorSettings", None) or torch.cuda.memory._set_allocator_settings
    try:
        setter(settings)
    except Exception as exc:  # a private torch API: any failure leaves the default allocator, with a word why
        warnings.warn(f"saf3r: torch refused the pinned-allocator settings {settings!r} ({exc}); parking keeps "
                      f"torch's default cudaHostAlloc (set {CONF_VARIABLES[0]} to choose)", stacklevel=3)
        return False
    return True


def to_device(x: torch.Tensor, device) -> torch.Tensor:
    """``x`` on ``device``; a CPU tensor onto a CUDA device through pinned memory, without waiting for the device.

    Why: a copy from pageable host memory waits for the work queued on the device (a host-device sync), which in the
    middle of a forward keeps the host from running ahead of the GPU (BENCHMARKS.md, runs 29–31)."""
    if device is None or torch.device(device).type != "cuda" or x.device.type != "cpu":
        return x.to(device)
    use_host_register()  # before saf3r's first pinned block, as for parking
    return x.pin_memory().to(device, non_blocking=True)
