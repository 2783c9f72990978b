"""The handle of an adapter's memory-lean inference path (:meth:`Adapter.lean_path`): methods replaced on one module
instance, and hooks, all undone exactly by ``remove()``."""
from __future__ import annotations

import weakref
from typing import Callable, Iterable

import torch
from torch import nn

from saf3r_adapters.core.errors import Saf3rError
from saf3r_adapters.core.overrides import InstanceOverrides

_LEAN: "weakref.WeakKeyDictionary[nn.Module, LeanPathHandle]" = weakref.WeakKeyDictionary()


class LeanPathHandle(InstanceOverrides):
    """A live lean path on one model instance.

    Subclasses build the replacement methods and pass them with the module they replace them on (``owner``,
    called ``owner_name`` in messages).

    Attributes:
        last_kept_bytes: bytes of what the path kept for the heads in the latest forward (None before the first).
        last_kept_dtype: their dtype (None before the first forward).
    """

    def __init__(self, owner: nn.Module, overrides: dict[str, Callable], owner_name: str | None = None,
                 what: str = "lean"):
        if owner in _LEAN:
            raise Saf3rError(f"{what}: this model instance already runs the lean path; remove() that handle first")
        replaced = [name for name in overrides if name in vars(owner)]
        if replaced:
            raise Saf3rError(f"{what}: {owner_name or type(owner).__name__}.{replaced[0]} is already replaced on "
                             "this instance (another patch?)")
        super().__init__(_LEAN, owner)
        self.last_kept_bytes: int | None = None
        self.last_kept_dtype: torch.dtype | None = None
        for name, fn in overrides.items():
            self.override(owner, name, fn)
        self.claim()

    def note_kept(self, tensors: Iterable[torch.Tensor]) -> None:
        """Record what the latest forward kept (``last_kept_bytes`` / ``last_kept_dtype``)."""
        kept = list(tensors)
        self.last_kept_bytes = sum(x.numel() * x.element_size() for x in kept)
        self.last_kept_dtype = kept[-1].dtype if kept else None
