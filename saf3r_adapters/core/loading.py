"""Getting a profile: from a file, a built-in name, the Hugging Face Hub, or made uniform for a model."""
from __future__ import annotations

import os
from typing import Any

from torch import nn

from saf3r_kernels import spec_from_dict

from saf3r_adapters.core import original_profiles
from saf3r_adapters.core.errors import Saf3rError
from saf3r_adapters.core.profile import Profile, _read_yaml, provenance
from saf3r_adapters.core.registry import get_registry
from saf3r_adapters.core.seed_import import import_original, is_original_format

HF_PREFIX = "hf://"


def load_profile(src: Any, model: nn.Module | None = None) -> Profile:
    """Load a profile from ``src``:

    - a :class:`Profile` (returned as is);
    - a path to a saf3r YAML profile or an original SAF3R JSON profile (detected by content);
    - a built-in profile name (``saf3r adapters`` lists them), or ``"dense"`` when ``model`` is given;
    - ``"hf://<org>/<repo>/<path/in/repo.yaml>"``, fetched with ``huggingface_hub`` (cached; offline-aware);
    - ``"original:vggt"`` / ``"original:pi3"`` / ``"original:da3-giant"``: the original SAF3R profile, fetched from
      its repository at a pinned commit and checksum (:mod:`saf3r_adapters.core.original_profiles`; cached).

    ``model`` (optional) names the model an original SAF3R JSON is for, when its layer count does not tell.
    """
    if isinstance(src, Profile):
        return src
    if not isinstance(src, (str, os.PathLike)):
        raise Saf3rError(f"cannot load a profile from {type(src).__name__}")
    text = os.fspath(src)
    if text.startswith(HF_PREFIX):
        return _load_file(_hf_download(text), model)
    if text.startswith(original_profiles.PREFIX):
        return _load_file(original_profiles.original_profile_path(text[len(original_profiles.PREFIX):]), model)
    if os.path.exists(text):
        return _load_file(text, model)
    if text == "dense" and model is not None:
        return uniform_profile(model, "dense")
    builtins = builtin_profiles()
    if text in builtins:
        return _load_file(builtins[text], model)
    raise Saf3rError(f"profile {text!r} is neither a file, a built-in profile name "
                     f"({', '.join(sorted(builtins)) or 'none installed'}), original:NAME nor an hf:// URL")


def builtin_profiles() -> dict[str, str]:
    names: dict[str, str] = {}
    for adapter in get_registry().adapters.values():
        names.update(adapter.builtin_profiles())
    return names


def _load_file(path, model: nn.Module | None) -> Profile:
    data = _read_yaml(path)
    if is_original_format(data):
        if model is None:
            return import_original(data, where=str(path))
        adapter = get_registry().resolve(model)
        sites = adapter.global_sites(model)
        return import_original(data, where=str(path), adapter=adapter.name, model=adapter.model_identity(model),
                               num_layers=len(sites), num_heads=sites[0].num_heads)
    return Profile.from_dict(data, where=str(path))


def _hf_download(url: str, offline_advice: str | None = None) -> str:
    """The local path of ``hf://<org>/<repo>/<file>`` (downloaded or cached). ``offline_advice`` replaces the
    default advice of the one-line error when it is neither cached nor reachable (a caller that needs the whole
    repository says so)."""
    parts = url[len(HF_PREFIX):].split("/")
    if len(parts) < 3 or not all(parts):
        raise Saf3rError(f"{url}: expected hf://<org>/<repo>/<file in repo>")
    repo_id, filename = "/".join(parts[:2]), "/".join(parts[2:])
    from huggingface_hub import hf_hub_download
    from huggingface_hub.errors import EntryNotFoundError, LocalEntryNotFoundError, RepositoryNotFoundError

    from saf3r_adapters.kit.hub import offline_unless_reachable

    offline_unless_reachable()
    try:
        return hf_hub_download(repo_id=repo_id, filename=filename)
    except LocalEntryNotFoundError:
        advice = offline_advice or (f"run `hf download {repo_id} {filename}` where there is network, or pass the "
                                    "file's path")
        raise Saf3rError(f"{url}: not in the local Hugging Face cache and the Hub cannot be reached (offline or "
                         f"HF_HUB_OFFLINE=1); {advice}") from None
    except (EntryNotFoundError, RepositoryNotFoundError) as exc:
        raise Saf3rError(f"{url}: not found on the Hugging Face Hub ({type(exc).__name__})") from None
    except OSError as exc:
        raise Saf3rError(f"{url}: could not be fetched from the Hugging Face Hub: {exc}") from None


def uniform_profile(model: nn.Module, kind: str, adapter=None, **params) -> Profile:
    """Every global head of ``model`` uses the same kernel, e.g. ``uniform_profile(model, "stride", stride=8)``;
    ``"dense"`` gives the all-dense profile."""
    adapter = adapter or get_registry().resolve(model)
    try:
        spec = spec_from_dict({"kind": kind, **params}, where=f"uniform_profile({kind!r})")
    except ValueError as exc:
        raise Saf3rError(str(exc)) from None
    sites = adapter.global_sites(model)
    if not sites:
        raise Saf3rError(f"{adapter.name}: the model has no global-attention layers")
    return Profile(adapter=adapter.name, model=adapter.model_identity(model), num_heads=sites[0].num_heads,
                   layers=[[spec] * site.num_heads for site in sites], head_dim=sites[0].head_dim,
                   provenance=provenance("saf3r.uniform_profile", kernel=spec.to_dict()))
