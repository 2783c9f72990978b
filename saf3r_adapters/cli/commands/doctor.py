"""``saf3r doctor``: what saf3r can use here (torch, CUDA, triton, upstream packages), with install commands."""
from __future__ import annotations

import importlib.util

NAME = "doctor"
HELP = "check torch, CUDA, triton and the upstream model packages; print install commands for what is missing"


def add_arguments(parser) -> None:
    pass


def run(args) -> int:
    import torch

    from saf3r_adapters import __version__
    from saf3r_adapters.core.registry import get_registry

    print(f"saf3r {__version__}")
    print(f"torch {torch.__version__}")
    if torch.cuda.is_available():
        print(f"CUDA {torch.version.cuda}: {torch.cuda.get_device_name(0)} (capability "
              f"{'.'.join(map(str, torch.cuda.get_device_capability(0)))})")
    else:
        print("CUDA: not available (saf3r runs the PyTorch reference kernels on CPU)")
    if importlib.util.find_spec("triton") is not None:
        import triton

        print(f"triton {triton.__version__}")
    else:
        print("triton: not installed (fast kernels off); install with: pip install \"saf3r[fast]\"")
    registry = get_registry()
    for name, adapter in sorted(registry.adapters.items()):
        missing = adapter.missing_upstream()
        if missing:
            print(f"{name}: missing {', '.join(missing)}; {adapter.install_advice()}")
        else:
            print(f"{name}: ok ({', '.join(adapter.requires)})")
    for problem in registry.failures:
        print(f"plugin {problem.plugin!r} failed to load: {problem.message}")
    return 0
