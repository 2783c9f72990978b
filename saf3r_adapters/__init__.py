"""saf3r: head-wise dynamic sparse global attention for feed-forward 3D reconstruction transformers.

    import saf3r_adapters as saf3r
    prof = saf3r.load_profile("profile.yaml")
    with saf3r.patch(model, prof):
        out = model(images)
"""
__version__ = "0.1.0"

from saf3r_adapters.core.errors import Saf3rError
from saf3r_adapters.core.hookspecs import hookimpl

# The rest of the public API imports torch: it is loaded on first use (PEP 562), so that `saf3r --help` and the
# plugins' entry-point modules, which need only `hookimpl`, start without it.
_LAZY = {
    "Adapter": ".core.adapter", "Anchor": ".core.adapter", "AttnSite": ".core.adapter", "DinoTap": ".core.adapter",
    "OriginalModel": ".core.adapter", "ResolutionSetting": ".core.adapter", "frame_attention_sites": ".core.adapter",
    "HubAdapter": ".kit.hub_adapter",
    "HeadParallel": ".running.parallel",
    "builtin_profiles": ".core.loading", "load_profile": ".core.loading", "uniform_profile": ".core.loading",
    "PatchHandle": ".core.patching", "patch": ".core.patching", "Profile": ".core.profile",
    "profile_model": ".profiling.profiler", "get_registry": ".core.registry",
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
