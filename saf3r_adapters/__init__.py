"""saf3r: head-wise dynamic sparse global attention for feed-forward 3D reconstruction transformers.

    import saf3r_adapters as saf3r
    prof = saf3r.load_profile("profile.yaml")
    with saf3r.patch(model, prof):
        out = model(images)
"""
__version__ = "0.1.0"

from .adapter import Adapter, Anchor, AttnSite, DinoTap
from .errors import Saf3rError
from .hookspecs import hookimpl
from .loading import builtin_profiles, load_profile, uniform_profile
from .parallel import HeadParallel
from .patching import PatchHandle, patch
from .profile import Profile
from .profiler import profile_model
from .registry import get_registry

__all__ = [
    "Adapter", "Anchor", "AttnSite", "DinoTap", "HeadParallel", "PatchHandle", "Profile", "Saf3rError", "builtin_profiles",
    "get_registry", "hookimpl", "load_profile", "patch", "profile_model", "uniform_profile",
]
