"""The kernels' settings read from the environment: each variable, its values (the first is the default), one reader.

They are read at every call, so a benchmark may change one between forwards; :func:`check` reads them all, so that
``saf3r_adapters.patch`` fails on a bad value with one line before any forward runs. Nothing heavy is imported here.
"""
from __future__ import annotations

import os
from contextlib import contextmanager

SPARSE_SDPA = "SAF3R_SPARSE_SDPA"
"""The SDPA backends of the kernels' calls on their kept keys (:mod:`saf3r_kernels.attend`)."""
DINO_SCHEDULE = "SAF3R_DINO_SCHEDULE"
"""The token-mode DINO kernel's schedule (:func:`saf3r_kernels.fast.token_schedule`)."""
DINO_BLOCK_KERNEL = "SAF3R_DINO_BLOCK_KERNEL"
"""Block mode's kernel (:func:`saf3r_kernels.fast.block_kernel`)."""

VALUES = {
    SPARSE_SDPA: ("default", "torch", "flash", "per_head", "8bit"),
    DINO_SCHEDULE: ("block_diagonal", "shared_keys", "shared_keys_64"),
    DINO_BLOCK_KERNEL: ("auto", "union", "lists"),
}


def read(variable: str, values: tuple[str, ...] | None = None) -> str:
    """``$variable``, else the first of its values (``values``, default :data:`VALUES`'s); another value is a
    ValueError naming the variable, the value and what it may be."""
    values = values or VALUES[variable]
    value = os.environ.get(variable) or values[0]
    if value not in values:
        raise ValueError(f"{variable}={value!r}: expected one of {', '.join(values)}")
    return value


def check() -> None:
    """Read every variable of :data:`VALUES` (the first bad one raises)."""
    for variable in VALUES:
        read(variable)


@contextmanager
def using(values: dict[str, str]):
    """``values`` (variable → value) set in the environment for the block; after it each variable is as it was,
    set to its earlier value or unset. For benchmarks and tests that run a setting other than the caller's."""
    earlier = {variable: os.environ.get(variable) for variable in values}
    os.environ.update(values)
    try:
        yield
    finally:
        for variable, value in earlier.items():
            if value is None:
                os.environ.pop(variable, None)
            else:
                os.environ[variable] = value
