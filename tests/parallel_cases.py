"""Head-parallel exactness cases, run in every process of a gloo group (``tests/test_parallel.py`` spawns them).

Each process builds the same seeded tiny model, runs the single-process patch as the reference and the
head-parallel patch on the same input, and checks that the outputs match.
"""
from __future__ import annotations

import os

import torch
import torch.distributed as dist

import saf3r_adapters as saf3r
from saf3r_adapters import Profile
from saf3r_adapters.core import registry
from saf3r_adapters.running.parallel import map_tensors
from saf3r_kernels import AnchorFrame, BroadcastAnchor, Dense, DinoTopK, OwnFrame, QProbeTopK, Skip, Stride

MIXED_KERNELS = [Stride(stride=3), DinoTopK(topk=2, source="qk"), QProbeTopK(stride=4), DinoTopK(topk=2),
                 AnchorFrame(), OwnFrame(), BroadcastAnchor(), Dense(), Skip(),
                 DinoTopK(topk=3, source="qk", mode="block", block=4), Stride(stride=2, offset=1)]
"""Rotated over the heads of every layer: every kind, both DINO-Top-K index sources, the q·k index shared across
layers and heads of different ranks."""

TOLERANCE = dict(rtol=1e-4, atol=1e-5)
"""fp32 on CPU: the kernels' floor (1e-5) on top of reordered float sums (the frame shards change the matmul
batch sizes of every frame-local layer)."""


def mixed_profile(model, adapter) -> Profile:
    sites = adapter.global_sites(model)
    heads = sites[0].num_heads
    layers = [[MIXED_KERNELS[(layer * heads + h) % len(MIXED_KERNELS)] for h in range(heads)]
              for layer in range(len(sites))]
    return Profile(adapter=adapter.name, model=adapter.model_identity(model), num_heads=heads, layers=layers,
                   head_dim=sites[0].head_dim)


def run_case(adapter_name: str, profile_kind: str, num_frames: int, image_hw=(28, 42), batch: int = 1,
             shard_outputs: bool = False, group=None):
    """Single-process vs head-parallel (over ``group``) outputs of the tiny ``adapter_name`` model (``"vggt-lean"``:
    VGGT on its lean path, as the benchmark runs it); with ``shard_outputs`` also ``HeadParallel(outputs="shard")``'s
    outputs against the expected ones of its frames. Returns the parallel patch handle."""
    lean = adapter_name == "vggt-lean"
    adapter = registry.get_registry().adapter("vggt" if lean else adapter_name)
    torch.manual_seed(0)
    model = adapter.tiny()
    if lean:
        from saf3r_vggt.lean import lean as lean_path

        lean_path(model)  # kept layer outputs as produced: outputs bitwise the upstream ones
    args, kwargs = adapter.example_inputs(model, num_frames, image_hw, batch)
    prof = (saf3r.uniform_profile(model, "dense", adapter=adapter) if profile_kind == "dense"
            else mixed_profile(model, adapter))
    with torch.no_grad():
        with saf3r.patch(model, prof, adapter=adapter) as handle:
            expected = model(*args, **kwargs)
            expected_anchor = handle.last_anchor
        with saf3r.patch(model, prof, adapter=adapter, parallel=saf3r.HeadParallel(group)) as handle:
            got = model(*args, **kwargs)
    where = f"{adapter_name}/{profile_kind}/S={num_frames}"
    compare(expected, got, where)
    if expected_anchor is not None:
        assert torch.equal(handle.last_anchor, expected_anchor), (handle.last_anchor, expected_anchor)
    if profile_kind == "dense" and num_frames % dist.get_world_size(group) == 0:
        # the same dense layers through torch's context-parallel ring attention instead of the all-to-alls
        with torch.no_grad(), saf3r.patch(model, prof, adapter=adapter,
                                          parallel=saf3r.HeadParallel(group, dense="ring")):
            compare(expected, model(*args, **kwargs), where + " (ring)")
    if shard_outputs:
        with torch.no_grad(), saf3r.patch(model, prof, adapter=adapter,
                                          parallel=saf3r.HeadParallel(group, outputs="shard")) as shard_handle:
            got = model(*args, **kwargs)
        frames = shard_handle.last_frames.expand(batch, -1)  # [B, S_r] input frames of this rank's outputs
        rows = torch.arange(batch)[:, None]
        compare(map_tensors(expected, lambda x: x[rows, frames]), got, where + " (shard)")
    return handle


def compare(expected, got, where):
    if isinstance(expected, torch.Tensor):
        torch.testing.assert_close(got, expected, **TOLERANCE, msg=lambda m: f"{where}: {m}")
    elif isinstance(expected, dict):
        assert set(got) == set(expected), (where, set(got) ^ set(expected))
        for key in expected:
            compare(expected[key], got[key], f"{where}.{key}")
    elif isinstance(expected, (list, tuple)):
        assert len(got) == len(expected), where
        for i, (e, g) in enumerate(zip(expected, got)):
            compare(e, g, f"{where}[{i}]")


def worker(rank: int, world: int, port: int, world_cases: list[tuple], pair_cases: list[list[tuple]]) -> None:
    """``world_cases`` over all ranks, then the ranks in pairs (0-1, 2-3, ...), pair i running ``pair_cases[i]``
    over its own process group."""
    os.environ.update(MASTER_ADDR="127.0.0.1", MASTER_PORT=str(port))
    torch.set_num_threads(1)  # the test machine's cores are shared by all ranks
    dist.init_process_group("gloo", rank=rank, world_size=world)
    try:
        for case in world_cases:
            run_case(*case)
        pairs = [dist.new_group([r, r + 1]) for r in range(0, world, 2)]  # every rank creates every group
        for case in pair_cases[rank // 2]:
            run_case(*case, group=pairs[rank // 2])
    finally:
        dist.destroy_process_group()


if __name__ == "__main__":  # under torchrun: python -m torch.distributed.run ... tests/parallel_cases.py ADAPTER KIND S
    import sys

    dist.init_process_group("gloo")
    try:
        handle = run_case(sys.argv[1], sys.argv[2], int(sys.argv[3]))
        print(f"rank {dist.get_rank()} of {dist.get_world_size()}: outputs match; shard {handle.last_shard.bounds}, "
              f"share {[round(x, 3) for x in handle.assignment.share()]}", flush=True)
    finally:
        dist.destroy_process_group()
