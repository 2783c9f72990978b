"""``saf3r adapters``: installed adapters, their model names and built-in profiles, and plugins that failed."""
from __future__ import annotations

NAME = "adapters"
HELP = "list installed model adapters and report plugins that failed to load"


def add_arguments(parser) -> None:
    pass


def run(args) -> int:
    from saf3r_adapters.core.registry import get_registry

    registry = get_registry()
    for name, adapter in sorted(registry.adapters.items()):
        missing = adapter.missing_upstream()
        state = "ready" if not missing else f"upstream missing ({', '.join(missing)}): {adapter.install_advice()}"
        print(f"{name:14s} plugin={registry.adapter_source[name]:14s} models={', '.join(adapter.model_names)}")
        print(f"{'':14s} {state}")
        if adapter.resolution is not None:
            print(f"{'':14s} resolution: {adapter.resolution.describe()}")
        if adapter.demo_model is not None:
            print(f"{'':14s} demo model: {adapter.demo_model}")
        for profile in sorted(adapter.builtin_profiles()):
            print(f"{'':14s} profile: {profile}")
    for problem in registry.failures:
        print(f"FAILED   plugin {problem.plugin!r}: {problem.message}")
    for problem in registry.duplicates:
        print(f"DUPLICATE plugin {problem.plugin!r}: {problem.message}")
    for name in registry.skipped:
        print(f"SKIPPED  plugin {name!r} (SAF3R_PLUGINS / SAF3R_DISABLED_PLUGINS)")
    if not registry.adapters:
        print("no adapters installed")
    return 0

