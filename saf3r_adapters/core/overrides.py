"""Methods replaced on module instances, and hooks, undone exactly: what a patch and a lean path both install."""
from __future__ import annotations

import weakref
from typing import Any, Callable

from torch import nn


class InstanceOverrides:
    """Instance attributes that shadow a module class's methods, and registered hooks, with one exact undo; the
    handle owns ``owner`` in ``registry`` (one live handle of its kind per model instance) once installed.

    Subclasses call :meth:`override` per replaced method, append hook handles to ``self._hooks``, call
    :meth:`claim` when installed, and :meth:`undo_overrides` if the install fails part-way; :meth:`remove` (or
    leaving the ``with`` block) restores the modules: the class methods show through again, no hooks are left.
    """

    def __init__(self, registry: "weakref.WeakKeyDictionary[nn.Module, Any]", owner: nn.Module):
        self._registry, self._owner = registry, owner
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

    def claim(self) -> None:
        """Register this handle as the owner's live one (after a complete install)."""
        self._registry[self._owner] = self

    @property
    def active(self) -> bool:
        return self._registry.get(self._owner) is self

    def remove(self) -> None:
        """Restore the model exactly (the classes' own methods, no hooks). Calling it twice is harmless."""
        if self.active:
            del self._registry[self._owner]
        self.undo_overrides()

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self.remove()
