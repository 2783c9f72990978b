"""saf3r_kernels: the sparse-attention kernels of saf3r (no model or adapter imports here)."""
from .context import KernelContext
from .dispatch import HeadGroup, LayerPlan, run_layer
from .kinds import KINDS, Kind, register_fast, register_kind, spec_from_dict
from .layout import TokenLayout
from .specs import (AnchorFrame, BroadcastAnchor, Dense, DinoTopK, KernelSpec, OwnFrame, QProbeTopK, Skip, Stride,
                    built_from_qk)

TRITON_OLDEST = "3.6"
"""The oldest Triton the fast kernels are known to compile (``benchmarks/kernel_compile.py``, sm_90) and run with: the
device's. The ``fast`` extra asks for it (a test holds pyproject.toml to this value); ``saf3r doctor`` flags an older
one."""

__all__ = [
    "TRITON_OLDEST", "KINDS", "AnchorFrame", "BroadcastAnchor", "Dense", "DinoTopK", "HeadGroup", "KernelContext", "KernelSpec",
    "Kind", "LayerPlan", "OwnFrame", "QProbeTopK", "Skip", "Stride", "TokenLayout", "register_fast",
    "built_from_qk", "register_kind", "run_layer", "spec_from_dict",
]
