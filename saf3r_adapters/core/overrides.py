"""Methods replaced on module instances, and hooks, undone exactly: what a patch and a lean path both install."""
from __future__ import annotations

from typing import Any, Callable

from torch import nn


class InstanceOverrides:
    """Instance attributes that shadow a module class's methods, and registered hooks, with one exact undo.

    Subclasses call :meth:`override` per replaced method, append hook handles to ``self._hooks`` and call
    :meth:`undo_overrides` to restore the modules (the class methods show through again, no hooks are left).
    """

    def __init__(self):
        self._overrides: list[tuple[nn.Module, str]] = []
        self._hooks: list[Any] = []

    def override(self, module: nn.Module, name: str, fn: Callable) -> None:
        setattr(module, name, fn)
        self._overrides.append((module, name))

    def undo_overrides(self) -> None:
        """Remove every override and hook made so far (also part-way through an install). Harmless twice."""
        for module, name in self._overrides:
            module.__dict__.pop(name, None)
        self._overrides.clear()
        for hook in self._hooks:
            hook.remove()
        self._hooks.clear()
