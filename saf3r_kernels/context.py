"""Per-input state shared by every global layer and head during one forward."""
from __future__ import annotations

from typing import Callable, Hashable

import torch

from .layout import TokenLayout


class KernelContext:
    """What kernels need beyond q, k, v: the token layout, and indices computed once per input.

    ``dino_features``: ``[B, S, P, C]`` patch features from the adapter's DINO tap, in global-block frame order,
    or None when the model's DINO tap did not fire (then ``dino_topk`` heads with ``source="dino"`` fail loudly).
    Per-input index tensors (DINO Top-K) are cached here (:meth:`cached`), and so are the layout's key sets
    (:meth:`keys`), so that nothing of one input stays on the device after its forward. Between the layers that
    read the indices the patch parks the large ones in pinned host memory (:meth:`park`; the next :meth:`cached`
    brings them back), so they do not add to the peak of the frame blocks in between; it drops them
    (:meth:`release`) after the last such layer, and everything (:meth:`close`) after the last global layer.
    """

    PARK_MIN_BYTES = 64 << 20
    """Tensors smaller than this stay on the device: parking them would cost more time than the memory is worth."""

    def __init__(self, layout: TokenLayout, dino_features: torch.Tensor | None = None):
        self.layout = layout
        self.dino_features = dino_features
        self._cache: dict[Hashable, object] = {}
        self._parked: dict[Hashable, torch.device] = {}
        self._host: dict[Hashable, torch.Tensor] = {}
        self._keys: dict[Hashable, torch.Tensor] = {}

    def keys(self, key: Hashable, build: Callable[[], torch.Tensor]) -> torch.Tensor:
        """A tensor that depends on the layout only (static key sets, special-token positions, query tiles), built
        on first use and kept for this input's layers (O(N) entries; :meth:`park` and :meth:`release` leave it).
        Why not a module-level cache: it would keep every layout's tensors on the device after its forward, into the
        model's heads (a peak above dense) and across frame counts."""
        if key not in self._keys:
            self._keys[key] = build()
        return self._keys[key]

    def cached(self, key: Hashable, build: Callable[[], object]):
        if key not in self._cache:
            self._cache[key] = build()
        elif key in self._parked:
            device = self._parked.pop(key)
            self._cache[key] = self._cache[key].to(device, non_blocking=True)
        return self._cache[key]

    def park(self) -> None:
        """Move the cached device tensors of at least :attr:`PARK_MIN_BYTES` to pinned host memory (copies
        ordered on the current stream, so the device memory is reused only after they finished). The cached
        tensors are read-only: the host copy made at the first park serves every later one, which then only drops
        the device tensor."""
        for key, value in self._cache.items():
            if (key not in self._parked and isinstance(value, torch.Tensor) and value.device.type == "cuda"
                    and value.numel() * value.element_size() >= self.PARK_MIN_BYTES):
                host = self._host.get(key)
                if host is None:
                    host = self._host[key] = torch.empty(value.shape, dtype=value.dtype, pin_memory=True)
                    host.copy_(value, non_blocking=True)
                self._parked[key] = value.device
                self._cache[key] = host

    def has(self, key: Hashable) -> bool:
        return key in self._cache

    def release(self) -> None:
        """Drop the cached indices (their memory goes back to the allocator once no kernel holds them)."""
        self._cache.clear()
        self._parked.clear()
        self._host.clear()

    def close(self) -> None:
        """Drop everything this input's layers shared: indices, key sets and DINO features. The patch calls it
        after the last global layer, so that nothing of saf3r's is alive in the rest of the forward (a model's
        peak can be there: DA3's backbone gathers its layer outputs after its last global block)."""
        self.release()
        self._keys.clear()
        self.dino_features = None
