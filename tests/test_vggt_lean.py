"""VGGT's memory-lean inference path (saf3r_vggt.lean) on a tiny random-init VGGT of the upstream classes, and the
end-to-end benchmark script in its CPU tiny mode."""
import json
import subprocess
import sys
from pathlib import Path

import pytest
import torch

from saf3r_vggt.adapter import VGGTAdapter

pytest.importorskip("vggt", reason=f"upstream VGGT is not installed: {VGGTAdapter.install_hint}")

import saf3r_adapters as saf3r  # noqa: E402
from saf3r_adapters import Saf3rError  # noqa: E402
from saf3r_adapters.testing import assert_outputs_equal, flatten_outputs, relative_change  # noqa: E402
from saf3r_vggt.lean import head_layers, layer_output_bytes, lean  # noqa: E402

pytestmark = pytest.mark.filterwarnings("ignore:`torch.cuda.amp.autocast:FutureWarning")
REPO = Path(__file__).resolve().parents[1]
IMAGE_HW = (28, 42)
FRAMES = 3


@pytest.fixture(scope="module")
def model():
    """The tiny VGGT with heads that read fewer layers than it has: depth {1, 3}, points {0, 1, 3}, camera {3}
    (the last); and a small track head reading {0, 2, 3}. So without the track head, layer 2 is read by nothing."""
    from vggt.heads.track_head import TrackHead

    torch.manual_seed(0)
    model = VGGTAdapter().tiny()
    model.point_head.intermediate_layer_idx = [0, 0, 1, 3]
    model.depth_head.intermediate_layer_idx = [1, 1, 3, -1]
    model.track_head = TrackHead(dim_in=128, features=8, hidden_size=32, iters=1, corr_levels=2, corr_radius=1)
    model.track_head.feature_extractor.intermediate_layer_idx = [0, 2, 2, 3]
    return model.eval()


@pytest.fixture(scope="module")
def images():
    return torch.rand(1, FRAMES, 3, *IMAGE_HW, generator=torch.Generator().manual_seed(1))


QUERY_POINTS = torch.tensor([[[5.0, 7.0], [20.0, 11.0], [33.0, 25.0]]])


def run(model, images, **kwargs):
    with torch.no_grad():
        return flatten_outputs(model(images, **kwargs))


def aggregator_outputs(model, images):
    """What the aggregator returns to the heads: ``(list of layer outputs, patch_start_idx)``."""
    seen = []
    hook = model.aggregator.register_forward_hook(lambda module, args, output: seen.append(output) and None)
    try:
        run(model, images)
    finally:
        hook.remove()
    return seen[0]


def test_kept_layers_come_from_the_heads_configs(model):
    assert head_layers(model) == {"camera_head": (3,), "depth_head": (1, 3), "point_head": (0, 1, 3),
                                  "track_head": (0, 2, 3)}
    assert "track_head" not in head_layers(model, track=False)
    with lean(model, track=False) as handle:
        assert handle.keep_layers == (0, 1, 3)
    with lean(model) as handle:
        assert handle.keep_layers == (0, 1, 2, 3)


def test_outputs_are_bitwise_those_of_the_unpatched_model(model, images):
    reference = run(model, images)
    upstream_layers, start = aggregator_outputs(model, images)
    with lean(model, track=False) as handle:
        assert_outputs_equal(run(model, images), reference, "lean path")
        layers, lean_start = aggregator_outputs(model, images)
    assert lean_start == start and len(layers) == len(upstream_layers) == 4
    assert layers[2] is None
    for i in (0, 1, 3):
        assert torch.equal(layers[i], upstream_layers[i])
    assert handle.last_kept_bytes == 3 * layer_output_bytes(model, FRAMES, IMAGE_HW, 4)


def test_track_head_runs_when_kept_and_is_refused_when_left_out(model, images):
    reference = run(model, images, query_points=QUERY_POINTS)
    assert {"track", "vis", "conf"} <= set(reference)
    with lean(model):
        assert_outputs_equal(run(model, images, query_points=QUERY_POINTS), reference, "lean path, track head")
    with lean(model, track=False), pytest.raises(Saf3rError, match="track head"):
        run(model, images, query_points=QUERY_POINTS)


@pytest.mark.parametrize("lean_first", [True, False])
def test_combines_with_a_sparse_profile_in_either_order(model, images, lean_first):
    profile = saf3r.uniform_profile(model, "qprobe_topk", stride=3)
    with saf3r.patch(model, profile):
        sparse = run(model, images)
    assert relative_change(sparse, run(model, images))["depth"] > 0  # the profile does change the outputs
    if lean_first:
        with lean(model, track=False), saf3r.patch(model, profile):
            both = run(model, images)
    else:
        with saf3r.patch(model, profile), lean(model, track=False):
            both = run(model, images)
    assert_outputs_equal(both, sparse, "lean path + sparse profile")


def test_bf16_storage_halves_the_kept_bytes_and_heads_still_compute_in_fp32(model, images):
    reference = run(model, images)
    with lean(model, track=False, dtype=torch.bfloat16) as handle:
        layers, _ = aggregator_outputs(model, images)
        out = run(model, images)
    assert {layers[i].dtype for i in (0, 1, 3)} == {torch.bfloat16}
    assert handle.last_kept_bytes == 3 * layer_output_bytes(model, FRAMES, IMAGE_HW, 2)
    assert {k: v.dtype for k, v in out.items()} == {k: v.dtype for k, v in reference.items()}
    change = relative_change(out, reference)
    assert 0 < change["depth"] < 1e-2 and max(change.values()) < 5e-2, change


def test_remove_restores_the_model_exactly(model, images):
    reference = run(model, images)
    agg = model.aggregator
    before = (set(vars(agg)), {name: len(m._forward_pre_hooks) for name, m in model.named_modules()})
    handle = lean(model, track=False, dtype=torch.bfloat16)
    assert handle.active and "forward" in vars(agg)
    handle.remove()
    handle.remove()  # harmless
    assert not handle.active
    assert (set(vars(agg)), {name: len(m._forward_pre_hooks) for name, m in model.named_modules()}) == before
    assert_outputs_equal(run(model, images), reference, "after remove()")
    with lean(model):  # and it can be applied again
        pass


def test_bad_uses_are_clear_errors(model):
    with lean(model):
        with pytest.raises(Saf3rError, match="already runs the lean path"):
            lean(model)
    with pytest.raises(Saf3rError, match=r"leaves out layer\(s\) \[1\] that depth_head reads"):
        lean(model, keep_layers=[0, 3], track=False)
    with pytest.raises(Saf3rError, match="refers to layer 4; the aggregator has 4 layers"):
        lean(model, keep_layers=[0, 1, 3, 4])
    with pytest.raises(Saf3rError, match="dtype"):
        lean(model, dtype="bf16")
    with pytest.raises(Saf3rError, match="expected a VGGT model"):
        lean(torch.nn.Linear(2, 2))
    agg = model.aggregator
    agg.forward = agg.forward  # someone else's instance patch
    try:
        with pytest.raises(Saf3rError, match="aggregator.forward is already replaced"):
            lean(model)
    finally:
        del agg.forward
    with lean(model, keep_layers=[0, 1, 2, -1]) as handle:  # more than the heads need is fine
        assert handle.keep_layers == (0, 1, 2, 3)


def test_released_vggt_keeps_4_of_24_layers():
    """The numbers of docs/design.md ("VGGT's lean path"): VGGT-1B (architecture on the meta device) at S=1000,
    518×392."""
    full = VGGTAdapter().build("vggt", "random", device="meta")
    assert head_layers(full) == {"camera_head": (23,), "depth_head": (4, 11, 17, 23),
                                 "point_head": (4, 11, 17, 23), "track_head": (4, 11, 17, 23)}
    per_layer = layer_output_bytes(full, 1000, (392, 518), 4)
    assert per_layer == 1000 * (28 * 37 + 5) * 2048 * 4 == 8_527_872_000
    assert (24 * per_layer, 4 * per_layer, 4 * per_layer // 2) == (204_668_928_000, 34_111_488_000,
                                                                   17_055_744_000)


def test_e2e_bench_runs_tiny_models_on_cpu(tmp_path):
    out = tmp_path / "e2e.json"
    cmd = [sys.executable, str(REPO / "benchmarks" / "e2e_bench.py"), "--out", str(out), "--device", "cpu",
           "--tiny", "--models", "vggt", "pi3", "da3-giant", "--frames", "2", "3", "--dense-max-frames", "2",
           "--profile", "uniform:dino_topk,source=qk,topk=1", "--sparsity", "0.2", "0.99"]
    done = subprocess.run(cmd, capture_output=True, text=True, cwd=REPO, timeout=120)
    assert done.returncode == 0, done.stderr[-3000:]
    results = json.loads(out.read_text())
    assert out.with_suffix(".png").stat().st_size > 0
    assert {"card", "precision", "torch", "backend", "total_s"} <= set(results["meta"])
    assert set(results["models"]) == {"vggt", "pi3", "da3-giant"}
    assert results["models"]["vggt"]["lean"]["keep_layers"] == [0, 1, 2, 3]
    assert results["models"]["vggt"]["tokens_per_frame"] == 4 * 6 + 5  # 56×84 input
    with_lean_path = {"vggt", "da3-giant"}
    assert results["models"]["da3-giant"]["lean"]["keep_layers"]
    for name, entry in results["models"].items():
        runs = {(r["frames"], r["config"]): r for r in entry["runs"]}
        expected = {"dense", "saf3r", "stride-0.20", "stride-0.99"}
        expected |= {"upstream"} if name in with_lean_path else set()
        assert {c for _, c in runs} == expected, name
        assert runs[(3, "dense")]["status"] == "skipped" and "--dense-max-frames" in runs[(3, "dense")]["reason"]
        assert runs[(2, "stride-0.99")]["status"] == "skipped"  # special tokens + anchor frame cap the sparsity
        for key in [(2, "dense"), (2, "saf3r"), (3, "saf3r"), (3, "stride-0.20")]:
            record = runs[key]
            assert record["status"] == "ok", (name, key, record)
            assert {"latency_s", "global_attention_s", "global_share", "non_global_s", "dino_index_s",
                    "regions_s", "lean"} <= set(record)
            assert 0 < record["global_attention_s"] < record["latency_s"]
            assert set(record["regions_s"]) == {"dino_encoder", "frame_blocks", "heads"}
            assert min(record["regions_s"].values()) > 0 and record["other_s"] > 0
        assert runs[(2, "saf3r")]["dino_index_s"] > 0 and runs[(2, "dense")]["dino_index_s"] == 0
        assert runs[(3, "stride-0.20")]["sparsity"] >= 0.2 and runs[(3, "stride-0.20")]["stride"] > 1
        assert "speedup_vs_dense" in runs[(2, "saf3r")] and "speedup_vs_dense" not in runs[(3, "saf3r")]
        assert runs[(2, "saf3r")]["lean"] == (name in with_lean_path)
    vggt_runs = {(r["frames"], r["config"]): r for r in results["models"]["vggt"]["runs"]}
    assert "lean_kept_dtype" not in vggt_runs[(2, "upstream")]
    assert vggt_runs[(2, "saf3r")]["lean_kept_dtype"] == "torch.bfloat16"  # --lean-dtype bf16 default
    da3_runs = {(r["frames"], r["config"]): r for r in results["models"]["da3-giant"]["runs"]}
    assert da3_runs[(2, "saf3r")]["lean_kept_dtype"] == "torch.float32"  # DA3's heads read fp32: kept as produced
