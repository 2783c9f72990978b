"""Per-input state shared by every global layer and head during one forward."""
from __future__ import annotations

from typing import Callable, Hashable

import torch

from .layout import TokenLayout


class KernelContext:
    """What kernels need beyond q, k, v: the token layout, and indices computed once per input.

    ``dino_features``: ``[B, S, P, C]`` patch features from the adapter's DINO tap, in global-block frame order,
    or None when the model's DINO tap did not fire (then ``dino_topk`` heads with ``source="dino"`` fail loudly).
    Per-input index tensors (DINO Top-K) are cached here; the patch drops them (:meth:`release`) after the last
    layer that reads them, and with the context, i.e. on the next input.
    """

    def __init__(self, layout: TokenLayout, dino_features: torch.Tensor | None = None):
        self.layout = layout
        self.dino_features = dino_features
        self._cache: dict[Hashable, object] = {}

    def cached(self, key: Hashable, build: Callable[[], object]):
        if key not in self._cache:
            self._cache[key] = build()
        return self._cache[key]

    def has(self, key: Hashable) -> bool:
        return key in self._cache

    def release(self) -> None:
        """Drop the cached indices (their memory goes back to the allocator once no kernel holds them)."""
        self._cache.clear()
