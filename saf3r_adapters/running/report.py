"""The one-page PNG report of a dense-versus-sparse run: head-profile grid, depth maps, timing, metrics."""
from __future__ import annotations

import textwrap
from collections import Counter
from pathlib import Path
from typing import Sequence

import numpy as np

from saf3r_adapters.core.kind_style import kind_colour
from saf3r_adapters.core.profile import Profile

TEXT_COLUMNS = 52  # characters per line of the metrics panel at fontsize 6.5 (the metric table is 42 wide)

def _profile_grid(ax, profile: Profile) -> None:
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch

    kinds = sorted({spec.kind for heads in profile.layers for spec in heads})
    index = {kind: i for i, kind in enumerate(kinds)}
    colours = [kind_colour(kind) for kind in kinds]
    ax.imshow([[index[s.kind] for s in heads] for heads in profile.layers], cmap=ListedColormap(colours),
              vmin=-0.5, vmax=len(kinds) - 0.5, aspect="auto")
    ax.set_xticks(range(profile.num_heads))
    ax.set_yticks(range(profile.num_layers))
    ax.set_xlabel("head")
    ax.set_ylabel("global layer")
    ax.set_title("kernel per head", fontsize=9)
    counts = Counter(s.kind for heads in profile.layers for s in heads)
    ax.legend(handles=[Patch(color=c, label=f"{k} ({counts[k]} heads)") for k, c in zip(kinds, colours)],
              loc="upper center", bbox_to_anchor=(0.5, -0.18), fontsize=7, frameon=False, ncol=2)


def _depth_range(depth: np.ndarray) -> tuple[float, float]:
    finite = depth[np.isfinite(depth)]
    if not finite.size:
        return 0.0, 1.0
    lo, hi = np.percentile(finite, [2, 98])
    return float(lo), float(hi if hi > lo else lo + 1e-6)


def write_report(path: Path, title: str, note: str, profile: Profile, images: np.ndarray,
                 depths: dict[str, np.ndarray], seconds: dict[str, float], lines: Sequence[str],
                 ground_truth: np.ndarray | None = None, views: Sequence[int] | None = None) -> None:
    """Write the report PNG.

    Args:
        title, note: the heading and a line under it (e.g. that the weights are a random init).
        profile: the sparse profile (drawn as the layer × head grid).
        images: ``[S, H, W, 3]`` uint8 input frames.
        depths: named ``[S, H, W]`` predicted depth maps in column order, e.g. ``{"dense": ..., "sparse": ...}``;
            per view they share one colour range (the first map's 2–98th percentiles), so they compare directly.
        seconds: forward time per run, e.g. ``{"dense": 1.9, "sparse": 1.2}``.
        lines: metric lines printed as text.
        ground_truth: ``[S, H, W]`` ground-truth depth, drawn first with its own range (predictions are up to scale).
        views: frames to show (default: up to 3 spread over the scene).
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    views = list(views) if views is not None else sorted({0, len(images) // 2, len(images) - 1})
    columns = ({"ground truth": ground_truth} if ground_truth is not None else {}) | depths
    cols = 1 + len(columns)
    fig = plt.figure(figsize=(12, 8.5))
    fig.suptitle(title, fontsize=13, fontweight="bold", y=0.985)
    fig.text(0.5, 0.95, "\n".join(textwrap.wrap(note, 150)), ha="center", va="top", fontsize=8.5, color="#b00020")
    grid = fig.add_gridspec(len(views), cols + 2, left=0.02, right=0.99, top=0.9, bottom=0.05, wspace=0.12,
                            hspace=0.25, width_ratios=[1] * cols + [0.15, 1.7])
    first_prediction = next(iter(depths))
    for row, view in enumerate(views):
        ax = fig.add_subplot(grid[row, 0])
        ax.imshow(images[view])
        ax.set_title(f"input, view {view}" if row == 0 else f"view {view}", fontsize=8)
        ax.axis("off")
        shared = _depth_range(depths[first_prediction][view])
        for col, (name, depth) in enumerate(columns.items(), start=1):
            lo, hi = _depth_range(depth[view]) if name == "ground truth" else shared
            ax = fig.add_subplot(grid[row, col])
            ax.imshow(depth[view], cmap="turbo_r", vmin=lo, vmax=hi)
            if row == 0:
                ax.set_title(f"{name} depth", fontsize=8)
            ax.axis("off")
    right = grid[:, cols + 1].subgridspec(3, 1, hspace=0.55, height_ratios=[1.3, 0.8, 1.4])
    _profile_grid(fig.add_subplot(right[0]), profile)
    ax = fig.add_subplot(right[1])
    names = list(seconds)
    ax.barh(names, [seconds[n] for n in names], color=["#3b4cc0", "#e76f51", "#2a9d8f"][: len(names)])
    for i, name in enumerate(names):
        ax.text(seconds[name], i, f" {seconds[name]:.2f} s", va="center", fontsize=8)
    ax.set_xlabel("forward time (s)", fontsize=8)
    ax.set_xlim(0, 1.35 * max(seconds.values()))
    ax.tick_params(labelsize=8)
    ax.set_title("timing", fontsize=9)
    ax = fig.add_subplot(right[2])
    ax.axis("off")
    # long lines (the speed-up with how it was measured) wrap inside the panel; indented continuation
    wrapped = [part for line in "\n".join(lines).splitlines()
               for part in (textwrap.wrap(line, TEXT_COLUMNS, subsequent_indent="  ") or [""])]
    ax.text(0, 1, "\n".join(wrapped), va="top", ha="left", fontsize=6.5, family="monospace")
    fig.savefig(path, dpi=110)
    plt.close(fig)
