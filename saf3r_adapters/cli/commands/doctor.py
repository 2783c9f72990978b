"""``saf3r doctor``: what saf3r can use here (torch, CUDA, triton, upstream packages), with install commands."""
from __future__ import annotations

import importlib.util
import re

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

        from saf3r_kernels import TRITON_OLDEST

        older = _release(triton.__version__) < _release(TRITON_OLDEST)
        print(f"triton {triton.__version__}" + (f": older than {TRITON_OLDEST}, the oldest the fast kernels are known "
                                                  f"to compile with; install with: pip install \"triton>={TRITON_OLDEST}\""
                                                  if older else ""))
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


def _release(version: str) -> tuple[int, ...]:
    # "3.6.0+git1234" -> (3, 6, 0): the numeric release, enough to compare against a ">=" bound
    return tuple(int(part) for part in re.findall(r"\d+", version.split("+")[0])[:3])
