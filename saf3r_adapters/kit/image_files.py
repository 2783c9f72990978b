"""Which files are images: the one suffix rule of ``saf3r run``'s ``--images`` and the profiler's calibration
folders (no torch: the CLI parses arguments without it)."""
from __future__ import annotations

from pathlib import Path

IMAGE_SUFFIXES = (".jpg", ".jpeg", ".png", ".bmp", ".webp", ".tif", ".tiff")


def images_in_folder(folder: str | Path) -> list[Path]:
    """Files directly in ``folder`` whose suffix (any case) is in :data:`IMAGE_SUFFIXES`, sorted by name."""
    return sorted(p for p in Path(folder).iterdir() if p.is_file() and p.suffix.lower() in IMAGE_SUFFIXES)
