"""Head-parallel global attention (saf3r_adapters.running.parallel): frame shards, the LPT head assignment, and outputs equal
to the single-process run on 2 and 4 gloo processes (tiny VGGT, π³, DA3; dense and mixed profiles; odd frame counts,
uneven shards, batch 2) and through `saf3r run` across two torchrun "nodes"."""
import importlib.util
import json
import os
import socket
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch
import torch.distributed as dist

import parallel_cases
import shared_data
import saf3r_adapters as saf3r
from saf3r_adapters import Profile, Saf3rError
from saf3r_adapters.cli.commands.run import without_option
from saf3r_adapters.running.parallel import FrameShard, assign_heads, qk_index_sources, torchrun_command
from saf3r_kernels import Dense, DinoTopK, Skip, Stride, TokenLayout

REPO = Path(__file__).resolve().parents[1]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


# ---- frame shards and head assignment (no processes) -----------------------------------------------------------------
def test_frame_shards_are_contiguous_and_as_even_as_possible():
    shards = [FrameShard(r, 4, 7) for r in range(4)]
    assert shards[0].bounds == (0, 2, 4, 6, 7)
    assert [(s.start, s.stop) for s in shards] == [(0, 2), (2, 4), (4, 6), (6, 7)]
    x = torch.arange(2 * 7).view(2, 7)
    assert torch.cat([s.local(x) for s in shards], 1).equal(x)
    assert FrameShard(1, 2, 3).sizes == [2, 1]


def test_fewer_frames_than_ranks_is_refused():
    with pytest.raises(Saf3rError, match="at least 4 frames"):
        FrameShard(0, 4, 3)


def test_heads_go_longest_first_to_the_least_loaded_rank_not_in_blocks():
    lay = TokenLayout(4, (3, 3), special_before=1)
    # contiguous blocks would give rank 0 both dense heads and rank 1 both strided ones
    prof = Profile(adapter="toy", model="toy", num_heads=4, head_dim=8,
                   layers=[[Dense(), Dense(), Stride(stride=4), Stride(stride=4)],
                           [Skip(), Stride(stride=2), Dense(), Skip()]])
    assignment = assign_heads(prof, lay, 8, 2)
    assert assignment.heads[0] == ((0, 2), (1, 3))
    assert assignment.heads[1] == ((2,), (0, 1, 3))  # per-rank head counts differ
    assert assignment.imbalance() > 1.0  # layer 1 cannot be split evenly: a dense head outweighs a stride-2 one
    dense, strided = Dense().flops(lay, 8), Stride(stride=4).flops(lay, 8)
    assert assignment.flops[0] == (dense + strided, dense + strided)
    assert sum(assignment.share()) == pytest.approx(1.0)
    record = assignment.to_dict()
    assert record["layers"][1]["heads"] == [[2], [0, 1, 3]] and record["world"] == 2


def test_every_head_is_assigned_once_and_loads_are_near_even():
    lay = TokenLayout(9, (5, 7), special_before=5)
    specs = parallel_cases.MIXED_KERNELS
    prof = Profile(adapter="toy", model="toy", num_heads=16, head_dim=16,
                   layers=[[specs[(layer + h) % len(specs)] for h in range(16)] for layer in range(6)])
    for world in (2, 4, 8):
        assignment = assign_heads(prof, lay, 16, world)
        for layer, heads in enumerate(assignment.heads):
            assert sorted(h for rank in heads for h in rank) == list(range(16)), (world, layer)
        # LPT bound: the busiest rank carries at most the mean plus the largest head
        for layer, loads in enumerate(assignment.flops):
            biggest = max(s.flops(lay, 16) for s in prof.layers[layer])
            assert max(loads) <= sum(loads) / world + biggest
        assert assignment == assign_heads(prof, lay, 16, world)  # the same on every rank


def test_qk_index_comes_from_the_first_layer_and_lowest_head_using_it():
    prof = Profile(adapter="toy", model="toy", num_heads=3, head_dim=8,
                   layers=[[Dense(), DinoTopK(topk=2), Dense()],
                           [Dense(), DinoTopK(topk=2, source="qk", mode="block"), DinoTopK(topk=2, source="qk")],
                           [DinoTopK(topk=2, source="qk"), DinoTopK(topk=5, source="qk"), Dense()]])
    assert qk_index_sources(prof) == {2: (1, 1), 5: (2, 1)}


def test_head_parallel_needs_a_process_group():
    assert not dist.is_initialized()
    with pytest.raises(Saf3rError, match="init_process_group"):
        saf3r.HeadParallel()


@pytest.fixture
def one_rank():
    """A one-process gloo group (what the refusals below need; no other process)."""
    dist.init_process_group("gloo", store=dist.HashStore(), rank=0, world_size=1)
    yield saf3r.HeadParallel()
    dist.destroy_process_group()


def test_adapter_without_frame_plan_is_refused(toy_registry, toy_model, one_rank):
    with pytest.raises(Saf3rError, match="does not support head parallelism"):
        saf3r.patch(toy_model, saf3r.uniform_profile(toy_model, "dense"), parallel=one_rank)
    assert "forward" not in vars(toy_model.global_blocks[0].attn)
    with pytest.raises(Saf3rError, match="'all' or 'shard'"):
        saf3r.HeadParallel(outputs="gathered")
    with pytest.raises(Saf3rError, match="'heads' or 'ring'"):
        saf3r.HeadParallel(dense="ulysses")


def test_inputs_that_are_not_frame_local_are_refused(one_rank):
    pytest.importorskip("vggt")
    pytest.importorskip("depth_anything_3")
    from saf3r_da3.adapter import DA3Adapter
    from saf3r_vggt.adapter import VGGTAdapter

    vggt = VGGTAdapter().tiny()
    with saf3r.patch(vggt, "dense", parallel=one_rank), pytest.raises(Saf3rError, match="track head"):
        vggt(torch.rand(1, 2, 3, 28, 28), query_points=torch.rand(1, 3, 2))
    da3 = DA3Adapter().tiny()
    with saf3r.patch(da3, "dense", parallel=one_rank), pytest.raises(Saf3rError, match="camera input"):
        da3(torch.rand(1, 2, 3, 28, 28), extrinsics=torch.eye(4).expand(1, 2, 4, 4))
    for model in (vggt, da3):  # the patch is gone and the model unchanged
        assert not any("forward" in vars(m) for m in model.modules())


# ---- exactness on 2 and 4 processes ------------------------------------------------------------------------------------
WORLD_CASES = [("vggt", "mixed", 5), ("pi3", "mixed", 6, (28, 42), 2), ("da3", "mixed", 7, (28, 42), 2, True)]
"""Over 4 ranks: shards 2+1+1+1, 2+2+1+1 (batch 2), 2+2+2+1 (batch 2, reference views reordered per batch element;
also with per-rank outputs)."""
PAIR_CASES = [[("vggt", "dense", 4), ("pi3", "dense", 3), ("da3", "dense", 4), ("vggt-lean", "mixed", 3)],
              [("vggt", "mixed", 3, (28, 42), 2, True), ("pi3", "mixed", 5, (42, 28)), ("da3", "mixed", 5, (28, 42), 2)]]
"""Over two 2-rank groups of the same 4 processes at once (odd frame counts: shards 2+1, 3+2). Dense cases with
even shards also run their layers through torch's ring attention (``HeadParallel(dense="ring")``)."""


UPSTREAM = {"vggt": "vggt", "vggt-lean": "vggt", "pi3": "pi3", "da3": "depth_anything_3"}


def installed(cases):
    """The cases whose upstream package is installed (CI has DA3 from PyPI; VGGT and π³ are installed by hand)."""
    return [case for case in cases if importlib.util.find_spec(UPSTREAM[case[0]]) is not None]


def test_outputs_equal_the_single_process_run_on_4_and_2_ranks():
    world_cases, pair_cases = installed(WORLD_CASES), [installed(cases) for cases in PAIR_CASES]
    if not world_cases:
        pytest.skip("none of VGGT, π³, DA3 is installed")
    torch.multiprocessing.spawn(parallel_cases.worker, args=(4, free_port(), world_cases, pair_cases), nprocs=4)


# ---- saf3r run under torchrun, two nodes ---------------------------------------------------------------------------------
def test_run_cli_across_two_torchrun_nodes_matches_one_process(tmp_path):
    pytest.importorskip("depth_anything_3")
    from saf3r_adapters.cli import main
    from saf3r_da3.adapter import DA3Adapter

    images = shared_data.kitchen_photos(tmp_path / "images", 3)
    torch.manual_seed(0)
    weights = tmp_path / "da3-small.pt"
    torch.save(DA3Adapter().build("da3-small", "random").state_dict(), weights)
    common = ["run", "--model", "da3-small", "--images", str(images), "--weights", str(weights), "--profile",
              "uniform:qprobe_topk,stride=3", "--process-res", "126", "--device", "cpu", "--quiet"]
    assert main(common + ["--out", str(tmp_path / "single")]) == 0

    port = free_port()
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    # torchrun's default (static) rendezvous: node 0 hosts it at the endpoint, --node-rank orders the nodes
    nodes = [subprocess.Popen([sys.executable, "-m", "torch.distributed.run", "--nnodes", "2", "--node-rank", str(i),
                               "--nproc-per-node", "1", "--rdzv-endpoint", f"127.0.0.1:{port}",
                               "-m", "saf3r_adapters.cli", *common,
                               "--out", str(tmp_path / "two_nodes")],
                              env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
             for i in range(2)]
    logs = [node.communicate(timeout=120)[0] for node in nodes]
    assert [node.returncode for node in nodes] == [0, 0], "\n".join(logs)
    summary = json.loads((tmp_path / "two_nodes" / "summary.json").read_text())
    assert summary["parallel"]["world"] == 2 and summary["parallel"]["backend"] == "gloo"
    assert sum(summary["parallel"]["head_share"]) == pytest.approx(1.0)
    single, parallel = (np.load(tmp_path / name / "depth.npz") for name in ("single", "two_nodes"))
    for key in ("depth", "conf"):
        np.testing.assert_allclose(parallel[key], single[key], rtol=1e-4, atol=1e-5, err_msg=key)


def test_nproc_relaunches_under_torchrun_without_the_option():
    argv = ["run", "--model", "vggt", "--nproc", "4", "--images", "x", "--nproc=2", "--out", "o"]
    assert without_option(argv, "--nproc") == ["run", "--model", "vggt", "--images", "x", "--out", "o"]
    command = torchrun_command(4, ["run", "--out", "o"])
    assert command[1:] == ["-m", "torch.distributed.run", "--standalone", "--nproc-per-node=4", "-m",
                           "saf3r_adapters.cli", "run", "--out", "o"]


# ---- the GPU benchmark, in its CPU mode --------------------------------------------------------------------------------
def test_dist_bench_runs_on_cpu_and_writes_every_measure(tmp_path):
    model = next((m for m in ("vggt", "da3") if importlib.util.find_spec(UPSTREAM[m])), None)
    if model is None:
        pytest.skip("neither VGGT nor DA3 is installed")
    out = tmp_path / "dist.json"
    result = subprocess.run([sys.executable, "-m", "torch.distributed.run", "--standalone", "--nproc-per-node", "2",
                             str(REPO / "benchmarks" / "dist_bench.py"), "--tiny", "--device", "cpu", "--frames", "3", "4",
                             "--model", "vggt" if model == "vggt" else "da3-small",
                             "--profile", "uniform:own_frame", "--out", str(out)],
                            env={**os.environ, "OMP_NUM_THREADS": "1"}, capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr[-3000:]
    record = json.loads(out.read_text())
    assert record["meta"]["world"] == 2 and record["meta"]["nccl_nvls_enable"] == "0"
    assert {(run["config"], run["frames"]) for run in record["runs"]} == {
        (config, s) for config in ("saf3r", "dense", "single-saf3r", "single-dense") for s in (3, 4)} | {
        ("dense-ring", 4)}  # ring attention needs S divisible by the ranks
    assert all(run["status"] == "ok" for run in record["runs"])
    runs = {run["config"]: run for run in record["runs"] if run["frames"] == 3}
    ring = next(run for run in record["runs"] if run["config"] == "dense-ring")
    assert ring["scaling_efficiency"] > 0 and "comm_share_max" not in ring
    for label in ("saf3r", "dense"):
        run = runs[label]
        assert len(run["ranks"]) == 2 and [r["shard"] for r in run["ranks"]] == [[0, 2, 3]] * 2
        assert sum(run["ranks"][0]["head_share"]) == pytest.approx(1.0)
        assert 0 < run["comm_share_max"] < 1 and run["latency_s"] > 0
        assert run["scaling_efficiency"] == pytest.approx(run["single_latency_s"] / (2 * run["latency_s"]))
    assert runs["single-saf3r"]["world"] == 1 and len(runs["single-saf3r"]["ranks"]) == 1
    assert "speedup_vs_dense" in runs["saf3r"]
    assert "speedup_vs_dense_ring" in next(r for r in record["runs"] if r["config"] == "saf3r" and r["frames"] == 4)
    assert runs["saf3r"]["sparsity"] == pytest.approx(2 / 3)  # own-frame attention over S=3 frames: 1 - 1/S
    assert runs["dense"]["sparsity"] == 0
