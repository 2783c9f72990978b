"""Evaluation: benchmark datasets, metrics, the demo scene."""
