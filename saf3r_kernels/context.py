"""Per-input state shared by every global layer and head during one forward."""
from __future__ import annotations

from typing import Callable, Hashable

import torch

from . import pinned
from .layout import TokenLayout


class ParkedTensors(dict):
    """Tensors of one input by key, each either on its device or parked in pinned host memory between the layers
    that read it; :meth:`fetch` brings a parked one back (copy ordered on the current stream). A value may also be a
    tuple of tensors (block mode's union lists): its device tensors are parked and brought back together.

    The tensors are read-only: the host copy made at the first :meth:`park` serves every later one, which then only
    drops the device tensor.
    """

    def __init__(self):
        super().__init__()
        self._parked: dict[Hashable, tuple[torch.device, tuple[bool, ...]]] = {}
        self._host: dict[Hashable, object] = {}

    def fetch(self, key: Hashable, build: Callable[[], object]):
        if key not in self:
            self[key] = build()
        elif key in self._parked:
            device, moved = self._parked.pop(key)
            parts = tuple(self.restore(part, device) if was_moved else part
                          for part, was_moved in zip(_parts(self[key]), moved))
            self[key] = _shaped_like(self[key], parts)
        return self[key]

    def park(self) -> None:
        """Move every device tensor to pinned host memory (copies ordered on the current stream, so the device
        memory is reused only after they finished)."""
        for key, value in list(self.items()):
            parts = _parts(value)
            if key in self._parked or not all(isinstance(part, torch.Tensor) for part in parts):
                continue
            moved = tuple(self.parks(part) for part in parts)
            if not any(moved):
                continue
            host = self._host.get(key)
            if host is None:
                host_parts = tuple(self._copy_to_host(part) if move else part for part, move in zip(parts, moved))
                host = self._host[key] = _shaped_like(value, host_parts)
            self._parked[key] = (next(part.device for part, move in zip(parts, moved) if move), moved)
            self[key] = host

    def _copy_to_host(self, value: torch.Tensor) -> torch.Tensor:
        if value.is_cuda:
            pinned.use_host_register()  # before the process's first pinned block (saf3r_kernels.pinned says why)
        host = self.host_buffer(value)
        host.copy_(value, non_blocking=True)
        return host

    @staticmethod
    def parks(value: torch.Tensor) -> bool:
        """Whether :meth:`park` moves ``value``: every non-empty CUDA tensor."""
        return value.device.type == "cuda" and value.numel() > 0

    @staticmethod
    def host_buffer(value: torch.Tensor) -> torch.Tensor:
        return torch.empty(value.shape, dtype=value.dtype, pin_memory=True)

    @staticmethod
    def restore(host: torch.Tensor, device: torch.device) -> torch.Tensor:
        return host.to(device, non_blocking=True)

    def clear(self) -> None:
        super().clear()
        self._parked.clear()
        self._host.clear()


def _parts(value) -> tuple:
    """A stored value as a tuple of its parts: a tensor is one part."""
    return value if isinstance(value, tuple) else (value,)


def _shaped_like(value, parts: tuple):
    """``parts`` stored the way ``value`` is: a tuple, or its one part (the inverse of :func:`_parts`)."""
    return parts if isinstance(value, tuple) else parts[0]


class KernelContext:
    """What kernels need beyond q, k, v: the token layout, and indices computed once per input.

    ``dino_features``: ``[B, S, P, C]`` patch features from the adapter's DINO tap, in global-block frame order,
    or None when the model's DINO tap did not fire (then ``dino_topk`` heads with ``source="dino"`` fail loudly).
    Per-input index tensors (DINO Top-K) are cached here (:meth:`cached`), and so are the layout's key sets
    (:meth:`keys`), so that nothing of one input stays on the device after its forward. After every global layer
    but the last the patch parks both in pinned host memory (:meth:`park`; the next access brings a tensor back),
    so none of them adds to the peak of what runs between global layers (frame blocks, MLPs); it drops the indices
    (:meth:`release`) after the last layer that reads them, and everything (:meth:`close`) after the last global
    layer.
    """

    def __init__(self, layout: TokenLayout, dino_features: torch.Tensor | None = None):
        self.layout = layout
        self.dino_features = dino_features
        self._cache = ParkedTensors()
        self._keys = ParkedTensors()

    def keys(self, key: Hashable, build: Callable[[], torch.Tensor]) -> torch.Tensor:
        """A tensor that depends on the layout only (static key sets, special-token positions, query tiles), built
        on first use and kept for this input's layers (O(N) entries; :meth:`release` leaves it).
        Why not a module-level cache: it would keep every layout's tensors on the device after its forward, into the
        model's heads (a peak above dense) and across frame counts."""
        return self._keys.fetch(key, build)

    def cached(self, key: Hashable, build: Callable[[], object]):
        """A per-input index (e.g. the DINO Top-K index), built on first use."""
        return self._cache.fetch(key, build)

    def park(self) -> None:
        """Move the cached indices and key sets on the device to pinned host memory until their next use."""
        self._cache.park()
        self._keys.park()

    def has(self, key: Hashable) -> bool:
        return key in self._cache

    def release(self) -> None:
        """Drop the cached indices (their memory goes back to the allocator once no kernel holds them)."""
        self._cache.clear()

    def close(self) -> None:
        """Drop everything this input's layers shared: indices, key sets and DINO features. The patch calls it
        after the last global layer, so that nothing of saf3r's is alive in the rest of the forward (a model's
        peak can be there: DA3's backbone gathers its layer outputs after its last global block)."""
        self.release()
        self._keys.clear()
        self.dino_features = None
