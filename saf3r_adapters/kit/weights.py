"""Building an upstream model with weights: a Hugging Face Hub id, a local checkpoint, or random init.

For upstream classes that are ``PyTorchModelHubMixin`` models (VGGT, π³, Depth Anything 3, MapAnything): they read
``config.json`` + ``model.safetensors`` from a Hub repo or a ``save_pretrained`` folder, respect the Hugging Face
cache and ``HF_HUB_OFFLINE``. Every failure becomes one :class:`Saf3rError` that says what to do.
"""
from __future__ import annotations

import contextlib
from pathlib import Path
from unittest import mock

import torch
from torch import nn

from saf3r_adapters.core.errors import Saf3rError

CHECKPOINT_SUFFIXES = (".safetensors", ".pt", ".pth", ".bin")


def build_hub_model(model_class: type, weights: str, device: str | torch.device = "cpu", **init_kwargs) -> nn.Module:
    """Build ``model_class(**init_kwargs)`` with ``weights`` and return it in eval mode on ``device``.

    Args:
        model_class: an ``nn.Module`` + ``PyTorchModelHubMixin`` class.
        weights: ``"random"`` (random init; with ``device="meta"`` the architecture alone, no memory), a folder
            written by ``save_pretrained`` (``config.json``, ``model.safetensors``), a state-dict file
            (``.safetensors``, ``.pt``, ``.pth``, ``.bin``), or a Hub repo id such as ``facebook/VGGT-1B``.
    """
    name = model_class.__name__
    if weights == "random":
        with construction_device(device):
            model = model_class(**init_kwargs)
        # Legacy constructors (VGGT's torch.FloatTensor(...) buffers) ignore the device context.
        return model.to(device).eval()
    path = Path(weights).expanduser()
    if path.is_dir():
        model = _from_pretrained(model_class, str(path), init_kwargs)
    elif path.is_file():
        model = model_class(**init_kwargs)
        load_state_dict_file(model, path)
    elif path.suffix in CHECKPOINT_SUFFIXES or weights.startswith(("/", ".", "~")):
        raise Saf3rError(f"{name} weights {weights!r}: no such file or directory")
    else:
        model = _from_pretrained(model_class, weights, init_kwargs)
    return model.to(device).eval()


@contextlib.contextmanager
def construction_device(device: str | torch.device):
    """Construct modules directly on ``device``. On the meta device, DINOv2-derived upstream code (VGGT, π³)
    calls ``.item()`` on ``torch.linspace(...)`` for its drop-path schedule, which a meta tensor cannot answer:
    that call is made on the CPU."""
    device = torch.device(device)
    with torch.device(device):
        if device.type != "meta":
            yield
            return
        linspace = torch.linspace

        def cpu_linspace(*args, **kwargs):
            kwargs.setdefault("device", "cpu")
            return linspace(*args, **kwargs)

        with mock.patch.object(torch, "linspace", cpu_linspace):
            yield


def load_state_dict_file(model: nn.Module, path: Path) -> None:
    """Load a state-dict file into ``model`` strictly (every key must match)."""
    try:
        if path.suffix == ".safetensors":
            from safetensors.torch import load_file

            state = load_file(str(path))
        else:
            state = torch.load(str(path), map_location="cpu", weights_only=True)
    except Exception as exc:
        raise Saf3rError(f"{path}: cannot read a state dict ({type(exc).__name__}: {exc})") from None
    if not isinstance(state, dict):
        raise Saf3rError(f"{path}: expected a state dict (a mapping of parameter names to tensors), "
                         f"got {type(state).__name__}")
    _load_strict(model, state, str(path))


def _load_strict(model: nn.Module, state: dict, where: str) -> None:
    try:
        result = model.load_state_dict(state, strict=False)
    except RuntimeError as exc:  # shape mismatches raise even with strict=False
        raise Saf3rError(f"{where}: the checkpoint does not fit {type(model).__name__}: "
                         f"{str(exc).splitlines()[-1].strip()}") from None
    problems = []
    if result.missing_keys:
        problems.append(f"{len(result.missing_keys)} missing key(s) (e.g. {result.missing_keys[0]!r})")
    if result.unexpected_keys:
        problems.append(f"{len(result.unexpected_keys)} unexpected key(s) (e.g. {result.unexpected_keys[0]!r})")
    if problems:
        raise Saf3rError(f"{where}: the checkpoint does not fit {type(model).__name__}: {'; '.join(problems)}")


def _from_pretrained(model_class: type, repo_or_dir: str, init_kwargs: dict) -> nn.Module:
    from huggingface_hub.errors import (EntryNotFoundError, GatedRepoError, HFValidationError,
                                        LocalEntryNotFoundError, RepositoryNotFoundError)

    from saf3r_adapters.kit.hub import offline_unless_reachable

    name = model_class.__name__
    if not Path(repo_or_dir).is_dir():
        offline_unless_reachable()
    try:
        return model_class.from_pretrained(repo_or_dir, strict=True, map_location="cpu", **init_kwargs)
    except LocalEntryNotFoundError:
        raise Saf3rError(f"{name} weights {repo_or_dir!r}: not in the local Hugging Face cache and the Hub cannot be "
                         "reached (offline or HF_HUB_OFFLINE=1); run `hf download "
                         f"{repo_or_dir}` where there is network, or pass a local checkpoint path") from None
    except GatedRepoError:
        raise Saf3rError(f"{name} weights {repo_or_dir!r}: a gated Hub repo; accept its license on huggingface.co "
                         "and log in (`hf auth login`)") from None
    except (RepositoryNotFoundError, EntryNotFoundError) as exc:
        raise Saf3rError(f"{name} weights {repo_or_dir!r}: not found on the Hugging Face Hub "
                         f"({type(exc).__name__})") from None
    except HFValidationError:
        raise Saf3rError(f"{name} weights {repo_or_dir!r}: neither a local file or folder nor a Hub repo id "
                         "(org/name)") from None
    except RuntimeError as exc:  # load_state_dict(strict=True): keys or shapes do not match
        raise Saf3rError(f"{name} weights {repo_or_dir!r}: the checkpoint does not fit the model: "
                         f"{str(exc).splitlines()[0]}") from None
    except OSError as exc:
        raise Saf3rError(f"{name} weights {repo_or_dir!r}: could not be fetched from the Hugging Face Hub: "
                         f"{exc}") from None
