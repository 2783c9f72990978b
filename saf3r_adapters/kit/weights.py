"""Building an upstream model with weights: a Hugging Face Hub id, a local checkpoint, or random init.

:func:`build_hub_model` for ``PyTorchModelHubMixin`` classes (VGGT, π³, MapAnything: ``config.json`` +
``model.safetensors`` from a Hub repo or a ``save_pretrained`` folder, with the Hugging Face cache and
``HF_HUB_OFFLINE``); :func:`read_state_dict` + :func:`load_state_dict` for models built otherwise (DA3's nets, made
from the package's configs). Every failure becomes one :class:`Saf3rError` that says what to do.
"""
from __future__ import annotations

import contextlib
import re
from pathlib import Path
from typing import Callable
from unittest import mock

import torch
from torch import nn

from saf3r_adapters.core.errors import Saf3rError

CHECKPOINT_SUFFIXES = (".safetensors", ".pt", ".pth", ".bin")
HUB_ID = re.compile(r"^[A-Za-z0-9][\w.-]*/[\w.-]+$")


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


def read_state_dict(weights: str, name: str,
                    check_config: Callable[[str | None, str], None] | None = None) -> dict[str, torch.Tensor]:
    """The state dict named by ``weights``, on CPU, for models that are not built by ``from_pretrained``.

    Args:
        weights: a state-dict file (``.safetensors``, ``.pt``, ``.pth``, ``.bin``), a folder holding
            ``model.safetensors`` (and optionally the Hub's ``config.json``), or a Hub repo id (``org/name``; its
            ``config.json`` and ``model.safetensors`` are downloaded or read from the cache).
        name: the model, for messages (e.g. ``DA3``).
        check_config: called as ``check_config(config_path, where)`` with the folder's or Hub repo's
            ``config.json`` (None where a folder has none) before the weights are read; raises to refuse them.
    """
    path = Path(weights).expanduser()
    if path.is_dir():
        file = path / "model.safetensors"
        if not file.is_file():
            raise Saf3rError(f"{weights}: no model.safetensors in this folder")
        if check_config is not None:
            config = path / "config.json"
            check_config(str(config) if config.is_file() else None, weights)
    elif path.is_file():
        file = path
    elif HUB_ID.match(weights):
        if check_config is not None:
            check_config(_hub_file(weights, "config.json", name), weights)
        file = Path(_hub_file(weights, "model.safetensors", name))
    else:
        raise Saf3rError(f"{name} weights {weights!r}: not a file, a folder, a Hub id (org/name) or 'random'")
    return read_state_dict_file(file)


def read_state_dict_file(path: Path) -> dict[str, torch.Tensor]:
    """The state dict in ``path`` (safetensors, or a ``torch.save`` file read with ``weights_only``), on CPU."""
    try:
        if path.suffix == ".safetensors":
            from safetensors.torch import load_file

            state = load_file(str(path), device="cpu")
        else:
            state = torch.load(str(path), map_location="cpu", weights_only=True)
    except ImportError:
        raise Saf3rError("reading .safetensors weights needs the safetensors package: pip install safetensors") from None
    except Exception as exc:  # a corrupt or foreign file: one message, not the loader's traceback
        raise Saf3rError(f"{path}: cannot read a state dict ({type(exc).__name__}: {exc})") from None
    if not isinstance(state, dict) or not all(isinstance(v, torch.Tensor) for v in state.values()):
        raise Saf3rError(f"{path}: expected a state dict (a mapping of parameter names to tensors), "
                         f"got {type(state).__name__}")
    return state


def load_state_dict_file(model: nn.Module, path: Path) -> None:
    """Load a state-dict file into ``model`` strictly (every key must match)."""
    load_state_dict(model, read_state_dict_file(path), str(path))


def load_state_dict(model: nn.Module, state: dict[str, torch.Tensor], where: str, strip_prefix: str = "",
                    ignore_prefixes: tuple[str, ...] = ()) -> None:
    """Load ``state`` into ``model`` strictly: every key must match, except that a key missing from ``state`` is
    fine when a tensor tied to it was loaded (files written by safetensors' ``save_model``, as the Hub checkpoints
    are, store tied tensors once, under one of their names).

    Args:
        where: where ``state`` came from, for messages.
        strip_prefix: removed from every key when every key has it (e.g. ``"model."`` of a wrapper module).
        ignore_prefixes: keys starting with one of these are dropped first (modules left out of ``model``).
    """
    if strip_prefix and state and all(key.startswith(strip_prefix) for key in state):
        state = {key[len(strip_prefix):]: value for key, value in state.items()}
    if ignore_prefixes:
        state = {key: value for key, value in state.items() if not key.startswith(ignore_prefixes)}
    try:
        result = model.load_state_dict(state, strict=False)
    except RuntimeError as exc:  # shape mismatches raise even with strict=False
        raise Saf3rError(f"{where}: the checkpoint does not fit {type(model).__name__}: "
                         f"{str(exc).splitlines()[-1].strip()}") from None
    tied: dict[int, set[str]] = {}
    for key, tensor in model.state_dict(keep_vars=True).items():
        tied.setdefault(id(tensor), set()).add(key)
    names_of = {key: names for names in tied.values() for key in names}
    missing = [key for key in result.missing_keys if not (names_of.get(key, {key}) - {key}) & state.keys()]
    problems = []
    if missing:
        problems.append(f"{len(missing)} missing key(s) (e.g. {missing[0]!r})")
    if result.unexpected_keys:
        problems.append(f"{len(result.unexpected_keys)} unexpected key(s) (e.g. {result.unexpected_keys[0]!r})")
    if problems:
        raise Saf3rError(f"{where}: the checkpoint does not fit {type(model).__name__}: {'; '.join(problems)}")


def _hub_file(repo_id: str, filename: str, name: str) -> str:
    """The local path of ``filename`` of Hub repo ``repo_id`` (downloaded or cached)."""
    from saf3r_adapters.core.loading import _hf_download

    try:
        return _hf_download(f"hf://{repo_id}/{filename}",
                            offline_advice=f"run `hf download {repo_id}` (config.json and model.safetensors) where "
                                           "there is network, or pass a local checkpoint path")
    except Saf3rError as exc:
        raise Saf3rError(f"{name} weights {repo_id!r}: {exc}") from None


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
