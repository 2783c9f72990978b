"""The saf3r plugin hooks. A plugin is a module (or object) with ``@saf3r_adapters.hookimpl`` functions, listed
under the ``saf3r.adapters`` entry-point group::

    [project.entry-points."saf3r.adapters"]
    mymodel = "saf3r_mymodel.plugin"

Entry-point modules are imported when saf3r starts: keep them free of torch and upstream imports (import those
inside the adapter's methods). Hook implementations take exactly the arguments named here, with no defaults.
"""
import pluggy

PROJECT = "saf3r"
hookspec = pluggy.HookspecMarker(PROJECT)
hookimpl = pluggy.HookimplMarker(PROJECT)


@hookspec
def saf3r_register_adapters(register):
    """Register model adapters by calling ``register(adapter)`` once per :class:`saf3r_adapters.Adapter`
    instance. The adapter exposes, for a model instance, its global-attention sites, DINO feature tap, anchor
    frame and per-input token layout. Adapter names must be unique across plugins."""


@hookspec
def saf3r_register_kernels(register):
    """Register extra kernel kinds by calling ``register(spec_class, reference_fn, fast=None, *, code=None,
    colour=None, dark=False, per_query=True)`` (:func:`saf3r_kernels.kinds.register_kind`): ``spec_class`` a frozen
    :class:`saf3r_kernels.KernelSpec` subclass with a unique ``kind``; ``reference_fn(spec, q, k, v, ctx) -> out``
    its PyTorch implementation on ``[B, H, N, D]`` head groups; ``fast`` the same for CUDA tensors (used there by
    the ``auto`` and ``fast`` backends); ``code`` / ``colour`` how ``saf3r inspect`` and the report draw it;
    ``per_query=False`` where the reference holds O(N·D) a head (SDPA on shared keys), so that the profiler scores
    more heads a call.
    A spec that reads DINO features says so with ``needs_dino_features`` (the patch then installs the DINO tap)."""
