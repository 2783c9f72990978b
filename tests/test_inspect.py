"""`saf3r inspect`: the layer x head table of kernels, the sparsity at a stated layout, the search's per-head NMSE,
and the PNG grid."""
import pytest
import torch

from saf3r_adapters import Profile, Saf3rError, load_profile
from saf3r_adapters.core.registry import get_registry
from saf3r_adapters.cli import main as cli_main
from saf3r_adapters.cli.commands.inspect import code, report, stated_layout
from saf3r_adapters.profiling.profiler import profile_qkv
from saf3r_kernels import (AnchorFrame, BroadcastAnchor, Dense, DinoTopK, OwnFrame, QProbeTopK, Skip, Stride,
                           TokenLayout)

LAYOUT = TokenLayout(8, (4, 4), special_before=1)


@pytest.fixture(scope="module")
def searched(tmp_path_factory):
    gen = torch.Generator().manual_seed(0)
    layers = [tuple(torch.randn(1, 3, LAYOUT.num_tokens, 16, generator=gen) for _ in range(3)) for _ in range(2)]
    prof = profile_qkv([(LAYOUT, None, layers)], 2, 3, 16, sparsity=0.8, adapter="toy", model="toy-tiny",
                       description="two random layers")
    return prof, prof.save(tmp_path_factory.mktemp("inspect") / "searched.yaml")


def test_codes_name_kind_and_parameters():
    assert [code(s) for s in (Dense(), Skip(), Stride(14), Stride(8, keep_anchor=False), QProbeTopK(stride=28),
                              QProbeTopK(topk=100, keep_special=False), DinoTopK(), DinoTopK(topk=8, source="qk"),
                              DinoTopK(mode="block", keep_special=False), AnchorFrame(keep_special=False), OwnFrame(),
                              BroadcastAnchor())] == [
        "dense", "skip", "S14", "S8-a", "Q28", "Qk100-s", "D4", "D8qk", "D4b-s", "anchor-s", "frame", "bcast"]


def test_report_shows_kernels_sparsity_and_nmse(searched):
    prof, _ = searched
    layout, source = stated_layout(prof, None, None, None)
    assert layout == LAYOUT and source == "the calibration layout"
    text = report(prof, layout, source)
    assert f"sparsity {prof.sparsity(LAYOUT, 16):.4f} at the calibration layout: 8 frames, grid 4x4" in text
    assert "calibration: two random layers" in text and "per-head NMSE, chosen / baseline" in text
    cost = prof.search["cost"]["flops"]
    assert f"budget: flops; FLOPs {cost['profile']:.4g} of dense at the calibration layout (baseline " \
           f"{cost['baseline']:.4g})" in text
    assert "estimated time: none (no latency table" in text
    assert not prof.search["over_budget"] and "left out" not in text  # the default candidates are within it
    reasons = [r for row in prof.search["choice"]["reason"] for r in row]
    assert "choices: " + ", ".join(f"{r} {reasons.count(r)}" for r in sorted(set(reasons))) in text
    table = text.split("per-head NMSE, chosen / baseline:\n")[1].splitlines()
    assert table[0].split() == ["layer", "h0", "h1", "h2"] and len(table[1].split()) == 4
    chosen, baseline = prof.search["nmse"]["chosen"][0][0], prof.search["nmse"]["baseline"][0][0]
    assert table[1].split()[1] == f"{chosen:.2g}/{baseline:.2g}"
    for heads in prof.layers:
        for spec in heads:
            assert f"{code(spec)} = {spec.label}" in text


def test_report_names_the_kernels_the_budget_left_out():
    gen = torch.Generator().manual_seed(1)
    layers = [tuple(torch.randn(1, 3, LAYOUT.num_tokens, 16, generator=gen) for _ in range(3))]
    prof = profile_qkv([(LAYOUT, None, layers)], 1, 3, 16, sparsity=0.8,
                       candidates=[Dense(), Stride(64, keep_anchor=False), DinoTopK(topk=16, mode="block")])
    text = report(prof, *stated_layout(prof, None, None, None))
    assert "left out, over the flops budget: dense, " in text and prof.search["over_budget"][0] == "dense"


def test_report_without_search_states_the_layout_it_uses():
    prof = Profile(adapter="toy", model="toy-tiny", num_heads=2, layers=[[Dense(), Stride(8)]])
    layout, source = stated_layout(prof, 32, None, None)
    assert (layout.num_frames, layout.grid, layout.special_per_frame, source) == (32, (37, 37), 1, "the layout given")
    text = report(prof, layout, source)
    assert "per-head NMSE" not in text and "(head_dim assumed 64)" in text
    assert f"sparsity {prof.sparsity(layout, 64):.4f}" in text
    assert stated_layout(prof, None, None, None)[1] == "a generic layout (no reference input of toy-tiny here)"


def test_report_uses_the_models_reference_input():
    da3 = get_registry().adapters.get("da3")
    if da3 is None:
        pytest.skip("the da3 adapter is not installed")
    try:
        da3.require_upstream()
    except Saf3rError as exc:
        pytest.skip(str(exc))
    layout, source = stated_layout(load_profile("da3-small-stride-0.85"), None, None, None)
    assert (layout.num_frames, layout.grid, layout.special_per_frame) == (128, (27, 36), 1)
    assert source == "128 frames of 378x504 (da3-small's input)"


def test_cli_inspect_writes_the_png(searched, tmp_path, capsys):
    _, path = searched
    png = tmp_path / "heads.png"
    assert cli_main(["inspect", str(path), "--png", str(png), "--frames", "16", "--grid", "6", "8"]) == 0
    out = capsys.readouterr().out
    assert "16 frames, grid 6x8" in out and f"wrote {png}" in out
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert cli_main(["inspect", str(tmp_path / "missing.yaml")]) == 2
    assert cli_main(["inspect", str(path), "--frames", "0"]) == 2
