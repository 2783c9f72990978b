"""Token layout of one global-attention sequence.

A global-attention block of an F3R model sees one flat sequence per batch element:

    [frame 0 tokens][frame 1 tokens] ... [frame S-1 tokens][global tokens]

and every frame holds ``special_before`` special tokens (camera / register tokens), the patch grid in row-major
order, then ``special_after`` special tokens. ``global_tokens`` belong to no frame (MapAnything's scale token).
Frames are in the order the global blocks see them, which is not always the input order (DA3 moves its reference
view to position 0).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import torch

from .pinned import to_device


@dataclass(frozen=True)
class TokenLayout:
    num_frames: int
    grid: tuple[int, int]
    special_before: int = 0
    special_after: int = 0
    global_tokens: int = 0
    anchor_frame: int = 0
    """Frame (sequence position) that anchor-based kernels use. Models without an anchor use frame 0, as the
    original SAF3R code does."""

    def __post_init__(self):
        if self.num_frames < 1:
            raise ValueError(f"TokenLayout: num_frames must be >= 1, got {self.num_frames}")
        if len(self.grid) != 2 or min(self.grid) < 1:
            raise ValueError(f"TokenLayout: grid must be two positive ints, got {self.grid}")
        for name in ("special_before", "special_after", "global_tokens"):
            if getattr(self, name) < 0:
                raise ValueError(f"TokenLayout: {name} must be >= 0, got {getattr(self, name)}")
        if not 0 <= self.anchor_frame < self.num_frames:
            raise ValueError(f"TokenLayout: anchor_frame {self.anchor_frame} outside 0..{self.num_frames - 1}")
        object.__setattr__(self, "grid", (int(self.grid[0]), int(self.grid[1])))

    @property
    def num_patches(self) -> int:
        """Patch tokens per frame."""
        return self.grid[0] * self.grid[1]

    @property
    def special_per_frame(self) -> int:
        return self.special_before + self.special_after

    @property
    def tokens_per_frame(self) -> int:
        return self.special_before + self.num_patches + self.special_after

    @property
    def num_tokens(self) -> int:
        """Length N of the global-attention sequence."""
        return self.num_frames * self.tokens_per_frame + self.global_tokens

    @property
    def num_special(self) -> int:
        """All tokens that are not patch tokens: per-frame special tokens and global tokens."""
        return self.num_frames * self.special_per_frame + self.global_tokens

    def frame_range(self, frame: int) -> tuple[int, int]:
        """[start, stop) of one frame's tokens in the sequence."""
        start = frame * self.tokens_per_frame
        return start, start + self.tokens_per_frame

    def patch_index(self, device=None) -> torch.Tensor:
        """Sequence positions of the patch tokens, ``[S, P]`` (frame-major, row-major grid)."""
        return to_device(self._patch_index, device)

    def special_index(self, device=None) -> torch.Tensor:
        """Sorted sequence positions of all special and global tokens, ``[num_special]``."""
        return to_device(self._special_index, device)

    def anchor_index(self, device=None) -> torch.Tensor:
        """Sequence positions of the anchor frame's tokens, ``[tokens_per_frame]``."""
        start, stop = self.frame_range(self.anchor_frame)
        return torch.arange(start, stop, device=device)

    def is_patch(self, device=None) -> torch.Tensor:
        """Boolean ``[N]``: True where the token is a patch token."""
        mask = torch.zeros(self.num_tokens, dtype=torch.bool)
        mask[self._patch_index.flatten()] = True
        return to_device(mask, device)

    def patch_groups(self, size: int, device=None) -> torch.Tensor:
        """``[S·ceil(P/size), size]`` patch numbers (``frame·P + patch``, -1 = padding) of spatially compact groups
        of ``size`` patches of one frame, frame-major: each frame's patches in raster order of th×tw tiles
        (th = 2**(floor(log2 size) // 2), tw = size // th: 4×4 for 16, 8×8 for 64, 1×2 for 2), cut into runs of
        ``size``. Block-mode DINO Top-K shares key lists within these groups and the token-mode kernel tiles its
        queries by them: neighbours in 2D share more correspondences than a strip of one row."""
        if size < 1:
            raise ValueError(f"TokenLayout.patch_groups: size must be >= 1, got {size}")
        rows, cols = self.grid
        th = 2 ** (int(math.log2(size)) // 2)
        tw = size // th
        r, c = torch.arange(rows).repeat_interleave(cols), torch.arange(cols).repeat(rows)
        order = ((r // th) * -(-cols // tw) + c // tw) * size + (r % th) * tw + c % tw
        s, p = self.num_frames, self.num_patches
        per_frame = -(-p // size)
        padded = torch.full((per_frame * size,), -1, dtype=torch.long)
        padded[:p] = order.argsort()  # the keys are distinct, so the order is fully determined
        local = padded.view(per_frame, size)
        ids = torch.where(local >= 0, local[None] + (torch.arange(s) * p).view(s, 1, 1), local[None])
        return to_device(ids.view(s * per_frame, size), device)

    @cached_property
    def _patch_index(self) -> torch.Tensor:
        starts = torch.arange(self.num_frames) * self.tokens_per_frame + self.special_before
        return starts[:, None] + torch.arange(self.num_patches)[None, :]

    @cached_property
    def _special_index(self) -> torch.Tensor:
        frame_starts = torch.arange(self.num_frames)[:, None] * self.tokens_per_frame
        before = frame_starts + torch.arange(self.special_before)[None, :]
        after = frame_starts + self.special_before + self.num_patches + torch.arange(self.special_after)[None, :]
        tail = torch.arange(self.num_frames * self.tokens_per_frame, self.num_tokens)
        return torch.cat([before.flatten(), after.flatten(), tail]).sort().values
