"""How kernel kinds are drawn in ``saf3r inspect`` (table and PNG) and the run report: the code and colour of each
kind come from the kernel-kind table (:mod:`saf3r_kernels.kinds`), so both displays share one palette."""
from __future__ import annotations

from saf3r_kernels.kinds import KINDS, UNKNOWN_COLOUR


def kind_code(kind: str) -> str:
    """Short code of ``kind`` for layer × head tables (the kind name for kinds the table does not know)."""
    return KINDS[kind].code if kind in KINDS else kind


def kind_colour(kind: str) -> str:
    return KINDS[kind].colour if kind in KINDS else UNKNOWN_COLOUR


def kind_is_dark(kind: str) -> bool:
    """The kind's colour takes white labels."""
    return kind in KINDS and KINDS[kind].dark
