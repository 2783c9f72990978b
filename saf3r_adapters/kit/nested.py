"""Tensors inside nested model inputs and outputs (dicts, lists, tuples, dataclasses), found by one walk."""
from __future__ import annotations

import dataclasses
from typing import Any, Mapping

import torch


def flatten_outputs(output: Any, prefix: str = "") -> dict[str, torch.Tensor]:
    """Every tensor in a model output or input (nested dicts, lists, tuples, dataclasses), keyed by its path
    (``pose_enc_list.3``)."""
    if isinstance(output, torch.Tensor):
        return {prefix or "output": output}
    items: Any = ()
    if isinstance(output, Mapping):
        items = output.items()
    elif isinstance(output, (list, tuple)):
        items = enumerate(output)
    elif dataclasses.is_dataclass(output) and not isinstance(output, type):
        items = ((f.name, getattr(output, f.name)) for f in dataclasses.fields(output))
    flat: dict[str, torch.Tensor] = {}
    for key, value in items:
        flat.update(flatten_outputs(value, f"{prefix}.{key}" if prefix else str(key)))
    return flat
