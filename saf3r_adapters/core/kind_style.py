"""How kernel kinds are drawn in ``saf3r inspect`` (table and PNG) and the run report: the code and colour of each
kind come from the kernel-kind table (:mod:`saf3r_kernels.kinds`), so both displays share one palette."""
from __future__ import annotations


def _entry(kind: str):
    # Imported on first draw, not with this module: the CLI's parser imports it and must not import torch.
    from saf3r_kernels.kinds import KINDS

    return KINDS.get(kind)


def kind_code(kind: str) -> str:
    """Short code of ``kind`` for layer × head tables (the kind name for kinds the table does not know)."""
    entry = _entry(kind)
    return entry.code if entry else kind


def kind_colour(kind: str) -> str:
    from saf3r_kernels.kinds import UNKNOWN_COLOUR

    entry = _entry(kind)
    return entry.colour if entry else UNKNOWN_COLOUR


def kind_is_dark(kind: str) -> bool:
    """The kind's colour takes white labels."""
    entry = _entry(kind)
    return bool(entry and entry.dark)
