"""saf3r: head-wise dynamic sparse global attention for feed-forward 3D reconstruction transformers.

    import saf3r_adapters as saf3r
    prof = saf3r.load_profile("profile.yaml")
    with saf3r.patch(model, prof):
        out = model(images)
"""
__version__ = "0.1.0"

from .errors import Saf3rError
from .hookspecs import hookimpl

# The rest of the public API imports torch: it is loaded on first use (PEP 562), so that `saf3r --help` and the
# plugins' entry-point modules, which need only `hookimpl`, start without it.
_LAZY = {
    "Adapter": ".adapter", "Anchor": ".adapter", "AttnSite": ".adapter", "DinoTap": ".adapter",
    "OriginalModel": ".adapter", "ResolutionSetting": ".adapter", "HubAdapter": ".hub_adapter",
    "HeadParallel": ".parallel",
    "builtin_profiles": ".loading", "load_profile": ".loading", "uniform_profile": ".loading",
    "PatchHandle": ".patching", "patch": ".patching", "Profile": ".profile", "profile_model": ".profiler",
    "get_registry": ".registry",
}

__all__ = sorted([*_LAZY, "Saf3rError", "hookimpl"])


def __getattr__(name: str):
    if name not in _LAZY:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    import importlib

    value = getattr(importlib.import_module(_LAZY[name], __name__), name)
    globals()[name] = value  # later lookups skip __getattr__
    return value


def __dir__():
    return __all__
