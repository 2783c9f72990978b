"""Offline head profiling: the search, calibration inputs, planted scenes, latency tables."""
