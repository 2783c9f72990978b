"""The plugin core: adapter base, hookspecs, registry, patching, profile format and sources."""
