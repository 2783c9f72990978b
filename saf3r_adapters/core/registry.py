"""Plugin loading and adapter resolution.

Plugins come from the ``saf3r.adapters`` entry-point group (built-in adapters use it too) and from in-process
registration (``get_registry().register_plugin(obj, name)``). Environment variables:

- ``SAF3R_DISABLE_PLUGIN_AUTOLOAD=1``: load no entry points (in-process plugins still work);
- ``SAF3R_PLUGINS=a,b``: load only these entry points;
- ``SAF3R_DISABLED_PLUGINS=a,b``: skip these entry points.

A plugin that fails to import or register is reported (warning, ``saf3r adapters``) and the others still load;
a second adapter with an already-registered name is reported as a duplicate and ignored.
"""
from __future__ import annotations

import importlib.metadata
import os
import warnings
from dataclasses import dataclass

import pluggy

from saf3r_adapters.core import hookspecs
from saf3r_adapters.core.adapter import Adapter
from saf3r_adapters.core.errors import Saf3rError

ENTRY_POINT_GROUP = "saf3r.adapters"


@dataclass(frozen=True)
class PluginProblem:
    plugin: str
    message: str


class Registry:
    """The installed adapters and kernel kinds, collected from saf3r plugins through pluggy hooks
    (:mod:`saf3r_adapters.core.hookspecs`). One process-wide instance: :func:`get_registry`.

    Plugins come from the ``saf3r.adapters`` entry points (unless ``SAF3R_DISABLE_PLUGIN_AUTOLOAD`` is set;
    ``SAF3R_PLUGINS`` / ``SAF3R_DISABLED_PLUGINS`` pick them) or :meth:`register_plugin`. A plugin that fails to
    import or register is recorded, not raised, so the others still load.

    Attributes:
        pm: the ``pluggy.PluginManager``.
        adapters: ``{adapter name: Adapter}`` of every registered adapter.
        adapter_source: ``{adapter name: plugin name}`` (the entry-point name for installed plugins).
        failures: :class:`PluginProblem` per plugin that failed to import or register (``saf3r adapters`` lists
            them).
        duplicates: :class:`PluginProblem` per adapter name registered twice (the first stays).
        skipped: names of entry points left out by ``SAF3R_PLUGINS`` / ``SAF3R_DISABLED_PLUGINS``.
    """

    def __init__(self):
        self.pm = pluggy.PluginManager(hookspecs.PROJECT)
        self.pm.add_hookspecs(hookspecs)
        self.adapters: dict[str, Adapter] = {}
        self.adapter_source: dict[str, str] = {}
        self.failures: list[PluginProblem] = []
        self.duplicates: list[PluginProblem] = []
        self.skipped: list[str] = []

    # ---- loading ----------------------------------------------------------------------------------------------
    def load_entry_points(self) -> None:
        if os.environ.get("SAF3R_DISABLE_PLUGIN_AUTOLOAD"):
            return
        allow = _env_list("SAF3R_PLUGINS")
        block = _env_list("SAF3R_DISABLED_PLUGINS")
        for ep in importlib.metadata.entry_points(group=ENTRY_POINT_GROUP):
            if (allow is not None and ep.name not in allow) or (block and ep.name in block):
                self.skipped.append(ep.name)
                continue
            if self.pm.has_plugin(ep.name):
                self._problem(self.duplicates, ep.name, f"entry point {ep.value!r} has the name of a plugin "
                              "already loaded; ignored")
                continue
            try:
                plugin = ep.load()
            except Exception as exc:  # a broken plugin must not take the others down
                self._problem(self.failures, ep.name, f"import of {ep.value!r} failed: {type(exc).__name__}: {exc}")
                continue
            self.register_plugin(plugin, ep.name)

    def register_plugin(self, plugin, name: str) -> None:
        """Register a plugin object/module and collect what its hooks register."""
        try:
            self.pm.register(plugin, name=name)
            self.pm.check_pending()
            _reject_default_args(self.pm, plugin)
        except Exception as exc:
            if self.pm.is_registered(plugin):
                self.pm.unregister(plugin)
            self._problem(self.failures, name, f"invalid plugin: {type(exc).__name__}: {exc}")
            return
        self._call(name, "saf3r_register_adapters", lambda adapter: self._add_adapter(adapter, name))
        self._call(name, "saf3r_register_kernels", _register_kernel)

    def unregister_plugin(self, name: str) -> None:
        plugin = self.pm.get_plugin(name)
        if plugin is not None:
            self.pm.unregister(plugin)
        for adapter_name in [a for a, src in self.adapter_source.items() if src == name]:
            del self.adapters[adapter_name], self.adapter_source[adapter_name]

    def _call(self, plugin_name: str, hook_name: str, register) -> None:
        # Each plugin's implementation is called on its own, so one plugin raising cannot drop the others' work.
        for impl in getattr(self.pm.hook, hook_name).get_hookimpls():
            if impl.plugin_name != plugin_name:
                continue
            try:
                impl.function(register=register)
            except Exception as exc:
                self._problem(self.failures, plugin_name, f"{hook_name} raised {type(exc).__name__}: {exc}")

    def _add_adapter(self, adapter: Adapter, source: str) -> None:
        if not isinstance(adapter, Adapter) or not adapter.name:
            raise TypeError(f"register() expects a named saf3r_adapters.Adapter instance, got {adapter!r}")
        if adapter.name in self.adapters:
            self._problem(self.duplicates, source, f"adapter name {adapter.name!r} is already registered by "
                          f"plugin {self.adapter_source[adapter.name]!r}; ignored")
            return
        self.adapters[adapter.name] = adapter
        self.adapter_source[adapter.name] = source

    @staticmethod
    def _problem(bucket: list, plugin: str, message: str) -> None:
        bucket.append(PluginProblem(plugin, message))
        warnings.warn(f"saf3r plugin {plugin!r}: {message}", RuntimeWarning, stacklevel=3)

    # ---- lookup -----------------------------------------------------------------------------------------------
    def adapter(self, name: str) -> Adapter:
        if name not in self.adapters:
            raise Saf3rError(f"unknown adapter {name!r} (installed: {', '.join(sorted(self.adapters)) or 'none'}; "
                             "see `saf3r adapters`)")
        return self.adapters[name]

    def adapter_for_model_name(self, model_name: str) -> Adapter:
        for adapter in self.adapters.values():
            if model_name in adapter.model_names:
                return adapter
        known = sorted(n for a in self.adapters.values() for n in a.model_names)
        raise Saf3rError(f"unknown model {model_name!r} (known: {', '.join(known) or 'none'}; see `saf3r adapters`)")

    def resolve(self, model) -> Adapter:
        """The adapter that handles a model instance; an error if none or several claim it."""
        found = [a for a in self.adapters.values() if _safe_matches(a, model)]
        if not found:
            raise Saf3rError(f"no saf3r adapter handles {type(model).__module__}.{type(model).__qualname__} "
                             f"(installed adapters: {', '.join(sorted(self.adapters)) or 'none'})")
        if len(found) > 1:
            raise Saf3rError(f"several adapters claim {type(model).__qualname__}: "
                             f"{', '.join(a.name for a in found)}; pass adapter= explicitly")
        return found[0]


def _reject_default_args(pm: pluggy.PluginManager, plugin) -> None:
    """pluggy never passes a hookimpl argument that has a default (it is an optional argument to pluggy), so an
    implementation with one is a plugin bug that would silently run with the default."""
    for caller in pm.get_hookcallers(plugin) or ():
        for impl in caller.get_hookimpls():
            if impl.plugin is plugin and impl.kwargnames:
                raise TypeError(f"{caller.name} has argument(s) with a default ({', '.join(impl.kwargnames)}); "
                                "hook implementations take the hookspec's arguments, without defaults")


def _safe_matches(adapter: Adapter, model) -> bool:
    try:
        return bool(adapter.matches(model))
    except Exception:
        return False


def _register_kernel(spec_class, reference_fn, fast=None, **display) -> None:
    """The ``register`` a ``saf3r_register_kernels`` hook receives: an entry of the kernel-kind table (imported
    here, not at module level, so that loading plugins does not import torch)."""
    from saf3r_kernels.kinds import register_kind

    register_kind(spec_class, reference_fn, fast, **display)


def _env_list(name: str) -> set[str] | None:
    value = os.environ.get(name)
    if value is None:
        return None
    return {part.strip() for part in value.split(",") if part.strip()}


_REGISTRY: Registry | None = None


def get_registry() -> Registry:
    """The process-wide registry, loading entry points on first use."""
    global _REGISTRY
    if _REGISTRY is None:
        _REGISTRY = Registry()
        _REGISTRY.load_entry_points()
    return _REGISTRY


def reset_registry() -> None:
    """Forget the registry (tests; the next :func:`get_registry` reloads entry points)."""
    global _REGISTRY
    _REGISTRY = None
