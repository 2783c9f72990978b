"""Offline head profiling: the budget (baseline stride, candidates), per-head NMSE scoring, profile_model on the toy
model (exact forward, valid profile, determinism, both DINO sources), online per-input indices in patch(),
calibration loading (image folders, ETH3D layout, preprocessing) and the `saf3r profile` CLI (toy model; DA3-small
random init)."""
import importlib.util
import math
from pathlib import Path

import pytest
import torch
from PIL import Image

import saf3r_adapters as saf3r
from saf3r_adapters import Profile, Saf3rError, patch, profile_model
from saf3r_adapters.profiling.calibration import (CalibrationScene, eth3d_scene_images, find_scenes, list_images,
                                        load_calibration, scene_inputs, uniform_sample)
from saf3r_adapters.cli import main as cli_main
from saf3r_adapters.evaluation.datasets import uniform_frame_indices
from saf3r_adapters.profiling.profiler import (TIE_ATOL, TIE_RTOL, HeadSearch, baseline_stride, default_candidates,
                                     layout_from_dict, profile_qkv, resolve_budget, search_budget,
                                     select_head)
from saf3r_adapters.profiling.synthetic import planted_scene
from saf3r_kernels import (AnchorFrame, Dense, DinoTopK, KernelContext, KernelSpec, LayerPlan, QProbeTopK,
                           Stride, TokenLayout, run_layer)
from toy_adapter import ToyAdapter
import shared_data

KITCHEN = shared_data.KITCHEN
VGGT_128 = TokenLayout(128, (37, 37), special_before=5)


def toy_scenes(count=2, frames=16, hw=(24, 24)):
    gen = torch.Generator().manual_seed(7)
    return [torch.rand(1, frames, 3, *hw, generator=gen) for _ in range(count)]


@pytest.fixture(scope="module")
def toy():
    return ToyAdapter().tiny()


@pytest.fixture(scope="module")
def toy_profile(toy):
    # At 16 frames of 2 + 6x6 tokens, dino_topk(topk=4) costs 20% of dense: a target of 0.75 lets it compete.
    return profile_model(toy, toy_scenes(), sparsity=0.75, adapter=ToyAdapter(), progress=False)


# ---- budget and candidates -------------------------------------------------------------------------------------
@pytest.mark.parametrize("sparsity", [0.75, 0.8, 0.85, 0.9, 0.95])
def test_baseline_is_the_smallest_stride_meeting_the_sparsity(sparsity):
    base = baseline_stride(VGGT_128, 64, sparsity)
    assert base.keep_special and base.keep_anchor  # at 128 frames the original's anchors fit
    dense = Dense().flops(VGGT_128, 64)
    assert 1 - base.flops(VGGT_128, 64) / dense >= sparsity
    denser = Stride(base.stride - 1, keep_special=True, keep_anchor=True)
    assert 1 - denser.flops(VGGT_128, 64) / dense < sparsity


def test_baseline_drops_anchor_then_special_tokens_on_small_layouts():
    few = TokenLayout(4, (4, 4), special_before=1)  # N = 68: the anchor frame alone is 25% of the keys
    assert baseline_stride(few, 64, 0.85) == Stride(12, keep_anchor=False)  # ceil(68/12) + 4 specials <= 10.2
    assert baseline_stride(TokenLayout(8, (2, 2), special_before=3), 64, 0.9) == Stride(
        12, keep_special=False, keep_anchor=False)  # N = 56, 24 special tokens; ceil(56/12) <= 5.6
    with pytest.raises(Saf3rError, match="cannot be reached"):
        baseline_stride(TokenLayout(2, (2, 2)), 64, 0.95)
    with pytest.raises(Saf3rError, match="in \\(0, 1\\)"):
        baseline_stride(VGGT_128, 64, 1.5)


def test_default_candidates_are_within_budget_and_cover_every_family():
    base = baseline_stride(VGGT_128, 64, 0.85)
    specs = default_candidates(base, VGGT_128, 64, ("dino", "qk"))
    assert specs[0] == base and len(set(specs)) == len(specs)
    assert all(s.flops(VGGT_128, 64) <= base.flops(VGGT_128, 64) for s in specs)
    strides = sorted(s.stride for s in specs if isinstance(s, Stride))
    assert strides == [base.stride << j for j in range(6)]
    qprobe = sorted(s.stride for s in specs if isinstance(s, QProbeTopK))
    first, budget = qprobe[0], base.flops(VGGT_128, 64)
    assert qprobe == [first << j for j in range(6)]
    assert first == base.stride or QProbeTopK(stride=first - 1).flops(VGGT_128, 64) > budget  # the densest that fits
    dino = {(s.source, s.topk) for s in specs if isinstance(s, DinoTopK)}
    assert dino == {(src, k) for src in ("dino", "qk") for k in (4, 16, 64)}
    assert {s.kind for s in specs} >= {"anchor_frame", "own_frame", "broadcast_anchor"}
    assert all(s.source == "qk" for s in default_candidates(base, VGGT_128, 64, ("qk",)) if isinstance(s, DinoTopK))


# ---- scoring ---------------------------------------------------------------------------------------------------
def random_qkv(layout, heads=3, dim=16, seed=0):
    gen = torch.Generator().manual_seed(seed)
    return [torch.randn(1, heads, layout.num_tokens, dim, generator=gen) for _ in range(3)]


def test_recorded_nmse_is_the_definition_and_head_chunking_does_not_change_it():
    layout = TokenLayout(8, (4, 4), special_before=1)
    q, k, v = random_qkv(layout)
    ctx = KernelContext(layout)
    dense = run_layer(LayerPlan([Dense()] * 3), q, k, v, ctx)
    specs = [Stride(3), QProbeTopK(stride=3), DinoTopK(topk=2, source="qk"), AnchorFrame()]
    results = []
    for chunk_bytes in (1 << 30, 1):  # all heads at once; one head per call
        search = HeadSearch(1, 3, 16, 0.5, candidates=specs, layout=layout, chunk_bytes=chunk_bytes)
        search.score(0, q, k, v, dense, KernelContext(layout))
        results.append(search.mean_nmse()[0])
    assert torch.allclose(results[0], results[1], rtol=1e-6, atol=1e-12)
    for c, spec in enumerate(search.candidates):
        # As inference runs the layer: one group, one context (the q·k source takes head 0's index for all heads).
        out = run_layer(LayerPlan([spec] * 3), q, k, v, KernelContext(layout))
        for h in range(3):
            ref = dense[:, h:h + 1]
            expected = float((out[:, h:h + 1] - ref).square().sum() / ref.square().sum())
            assert math.isclose(float(results[0][h, c]), expected, rel_tol=1e-5)


# ---- the tie rule ----------------------------------------------------------------------------------------------
def test_tie_rule_takes_the_cheapest_within_tolerance_and_says_why():
    costs = [1.0, 3.0]
    # The planted anchor-type head: both near exact, q-probe at 3x the cost is "better" by noise.
    assert select_head([4.5e-6, 4.2e-6], costs, [0, 1]) == (0, "near_exact", 1)
    # Within TIE_RTOL of the best: a tie, the cheaper kernel wins; beyond it the better one wins clearly.
    assert select_head([1.05e-3, 1.0e-3], costs, [0, 1]) == (0, "tie", 1)
    assert select_head([1.2e-3, 1.0e-3], costs, [0, 1]) == (1, "clear", 1)
    assert select_head([1e-2, 1e-3], costs, [0, 1]) == (1, "clear", 1)
    assert select_head([1e-2, 1e-3], costs, [0]) == (0, "clear", 0)  # only allowed candidates count
    assert TIE_RTOL == 0.1 and TIE_ATOL == 1e-5


def planted_nmse_search(values: dict[KernelSpec, list[float]], layout: TokenLayout) -> HeadSearch:
    """A search over one layer whose mean NMSE per head and candidate is ``values`` (planted, no scoring)."""
    specs = list(values)
    search = HeadSearch(1, len(values[specs[0]]), 64, 0.85, candidates=specs, layout=layout)
    for c, spec in enumerate(search.candidates):
        search._nmse_sum[0, :, c] = torch.tensor(values.get(spec, [1.0] * search.num_heads), dtype=torch.float64)
    search._count[:] = 1
    return search


def test_planted_anchor_head_near_tie_goes_to_anchor_frame_and_the_record_says_why():
    layout = TokenLayout(32, (37, 37), special_before=5)
    anchor, qprobe = AnchorFrame(), QProbeTopK(stride=14)
    assert 2.9 < qprobe.flops(layout, 64) / anchor.flops(layout, 64) < 3.1
    # head 0: the anchor-type head (4.5e-6 vs 4.2e-6); head 1: q-probe wins clearly.
    search = planted_nmse_search({anchor: [4.5e-6, 3e-3], qprobe: [4.2e-6, 1e-4]}, layout)
    prof = search.to_profile("toy", "toy", {"description": "planted"}, made_by="test")
    assert prof.layers[0][0] == anchor and prof.layers[0][1] == qprobe
    choice = prof.search["choice"]
    assert choice["reason"] == [["near_exact", "clear"]]
    assert choice["best"] == [["qprobe_topk-s14", "qprobe_topk-s14"]] and choice["best_nmse"] == [[4.2e-6, 1e-4]]
    costs = {c["name"]: c["flops"] for c in prof.search["candidates"]}
    assert choice["cost"] == [[costs["anchor_frame"], costs["qprobe_topk-s14"]]]
    assert prof.search["nmse"]["chosen"] == [[4.5e-6, 1e-4]]


# ---- shared indices: scored as they run ---------------------------------------------------------------------------
def inference_nmse(profile, scene, backend="reference") -> list[list[float]]:
    """Per-head NMSE of ``profile`` run as patch() runs it: one context for the whole forward, layers in order."""
    ctx = KernelContext(scene.layout, scene.dino_features)
    rows = []
    for (q, k, v), specs in zip(scene.layers, profile.layers):
        dense = run_layer(LayerPlan([Dense()] * len(specs)), q, k, v, ctx, backend)
        out = run_layer(LayerPlan(specs), q, k, v, ctx, backend)
        rows.append(((out - dense).square().sum(dim=(0, 2, 3)) / dense.square().sum(dim=(0, 2, 3))).tolist())
    return rows


@pytest.mark.parametrize("owner", [(0, 0), (0, 1), (1, 0)])
def test_qk_dino_heads_get_at_inference_the_index_they_were_scored_with(owner):
    types = [["correspondence", "anchor", "correspondence"], ["correspondence", "vertical", "correspondence"]]
    scene = planted_scene(types, num_frames=8, grid=(6, 6), gap=12.0, qk_noise=1.0, seed=3)
    prof = profile_qkv([scene.as_profiler_scene()], 2, 3, 64, sparsity=0.75, dino_sources=("qk",),
                       backend="reference", qk_index_owner=owner)
    qk_heads = [(l, h) for l, heads in enumerate(prof.layers) for h, spec in enumerate(heads)
                if isinstance(spec, DinoTopK)]
    record = prof.search["qk_index"]
    assert record["owner"] == list(owner)
    if qk_heads:  # the owner runs the group, so it is the first q·k DINO head of the forward
        assert min(qk_heads) == owner and record["topk_used"] == [prof.layers[owner[0]][owner[1]].topk]
        assert prof.search["choice"]["reason"][owner[0]][owner[1]] == "qk_index_owner"
    # Not a candidate before the owner (its index would come from another head).
    before = prof.search["nmse"]["candidates"]["dino_topk-qk"]
    assert all(before[l][h] is None for l in range(2) for h in range(3) if (l, h) < owner)
    for recorded, actual in zip(prof.search["nmse"]["chosen"], inference_nmse(prof, scene)):
        assert recorded == pytest.approx(actual, rel=1e-4, abs=1e-9)
    if owner == (0, 0):
        assert len(qk_heads) >= 3  # the correspondence heads share head 0's index


def test_profile_model_scores_each_dino_source_as_the_patched_forward_runs_it(toy):
    """Through the model: a profile whose every head runs one candidate, patched, gives every head the NMSE the
    search recorded for that candidate (the q·k index of head 0 of layer 0, reused by the later layers)."""
    from saf3r_adapters.core.patching import PatchHandle

    scene = toy_scenes(1)[0]
    specs = [DinoTopK(topk=2, source="qk"), DinoTopK(topk=2, source="dino")]
    prof = profile_model(toy, [scene], sparsity=0.75, candidates=specs, adapter=ToyAdapter(), progress=False,
                         backend="reference")
    for spec in specs:
        recorded = prof.search["nmse"]["candidates"][spec.label]
        uniform = Profile(adapter="toy", model=prof.model, num_heads=2, head_dim=16, layers=[[spec] * 2] * 2)
        seen = {}

        def factory(site, plan, context):
            def attend(q, k, v):  # the patched forward's attention, next to dense; dense goes on, as in profiling
                ctx = context()
                out, dense = run_layer(plan, q, k, v, ctx, "reference"), run_layer(
                    LayerPlan([Dense()] * 2), q, k, v, ctx)
                seen[site.layer] = ((out - dense).square().sum(dim=(0, 2, 3)) / dense.square().sum(dim=(0, 2, 3)))
                return dense
            return attend

        with torch.no_grad(), PatchHandle(toy, ToyAdapter(), uniform, "reference", attend_factory=factory):
            toy(scene)
        actual = [x for layer in range(2) for x in seen[layer].tolist()]
        assert actual == pytest.approx([x for row in recorded for x in row], rel=1e-4, abs=1e-9)


def test_candidates_over_the_budget_are_dropped_and_recorded():
    layout = TokenLayout(8, (4, 4), special_before=1)
    q, k, v = random_qkv(layout)
    prof = profile_qkv([(layout, None, [(q, k, v)])], 1, 3, 16, sparsity=0.8,
                       candidates=[Dense(), Stride(64, keep_anchor=False), AnchorFrame()])
    assert prof.search["over_budget"] == ["dense"]
    names = [c["name"] for c in prof.search["candidates"]]
    assert names[0] == prof.search["baseline"] and "stride-s64-no_anchor" in names and "dense" not in names
    with pytest.raises(Saf3rError, match="kernel specs"):
        profile_qkv([(layout, None, [(q, k, v)])], 1, 3, 16, candidates=["stride"])


def test_the_auto_budget_is_time_on_a_gpu_and_flops_elsewhere():
    assert resolve_budget("auto", "cuda") == resolve_budget("auto", torch.device("cuda", 0)) == "time"
    assert resolve_budget("auto", "cpu") == "flops"
    assert resolve_budget("flops", "cuda") == "flops" and resolve_budget("time", "cpu") == "time"
    with pytest.raises(Saf3rError, match="budget must be one of flops, time, auto"):
        resolve_budget("seconds", "cpu")
    layout = TokenLayout(8, (4, 4), special_before=1)
    q, k, v = random_qkv(layout)
    prof = profile_qkv([(layout, None, [(q, k, v)])], 1, 3, 16)  # no device: the FLOP budget
    assert prof.search["budget"] == "flops"
    assert search_budget("auto", None) == ("flops", None)  # no device: no table looked up
    table = object()
    assert search_budget("auto", "cuda", table) == ("time", table)  # a given table is used as it is


def test_a_layer_never_scored_is_an_error():
    layout = TokenLayout(8, (4, 4), special_before=1)
    q, k, v = random_qkv(layout)
    with pytest.raises(Saf3rError, match="never scored"):
        profile_qkv([(layout, None, [(q, k, v)])], 2, 3, 16)


# ---- profile_model on the toy model -------------------------------------------------------------------------------
def test_profile_model_gives_a_valid_profile_within_budget(toy, toy_profile, tmp_path):
    prof = toy_profile
    search = prof.search
    layout = layout_from_dict(search["layout"])
    assert layout == TokenLayout(16, (6, 6), special_before=2)
    base = baseline_stride(layout, 16, 0.75)
    assert search["baseline"] == base.label and base.keep_anchor and base.keep_special
    assert (prof.adapter, prof.model, prof.num_layers, prof.num_heads, prof.head_dim) == ("toy", "toy-tiny", 2, 2, 16)
    assert search["sparsity"] >= 0.75 and prof.sparsity(layout) >= 0.75
    assert search["calibration"]["num_scenes"] == 2 and search["calibration"]["scenes"] == ["scene0", "scene1"]
    assert prof.provenance["made_by"] == "saf3r.profile_model"
    for chosen, baseline in zip(search["nmse"]["chosen"], search["nmse"]["baseline"]):
        assert all(0 <= c <= b for c, b in zip(chosen, baseline))
    # Both DINO sources are candidates (the toy adapter has a DINO tap) and were scored.
    names = [c["name"] for c in search["candidates"]]
    assert "dino_topk" in names and "dino_topk-qk" in names
    assert all(math.isfinite(x) for row in search["nmse"]["candidates"]["dino_topk"] for x in row)
    loaded = Profile.load(prof.save(tmp_path / "toy.yaml"))
    assert loaded.layers == prof.layers and loaded.search == prof.search
    with patch(toy, loaded, adapter=ToyAdapter()) as handle:
        out = toy(toy_scenes(1)[0])
    assert torch.isfinite(out).all() and not handle.active


def test_profiling_forward_is_exact_restores_the_model_and_is_deterministic(toy, toy_profile):
    scenes = toy_scenes()
    expected = [toy(x) for x in scenes]
    seen = []
    hook = toy.register_forward_hook(lambda module, args, output: seen.append(output))
    toy.train()
    try:
        again = profile_model(toy, scenes, sparsity=0.75, adapter=ToyAdapter(), progress=False)
    finally:
        hook.remove()
    assert all(torch.equal(a, b) for a, b in zip(seen, expected))  # the dense forward, bitwise
    assert toy.training  # training flag restored
    toy.eval()
    assert all("forward" not in block.attn.__dict__ for block in toy.global_blocks)
    assert again.layers == toy_profile.layers and again.search["nmse"] == toy_profile.search["nmse"]


def test_each_scene_ends_with_a_stderr_line_splitting_its_time(toy, capsys):
    # A run stopped by a time limit keeps its stderr: per scene, its time, the scoring share and what was slowest.
    prof = profile_model(toy, toy_scenes(), sparsity=0.75, adapter=ToyAdapter(), progress=True, time_candidates=True)
    lines = [line for line in capsys.readouterr().err.splitlines() if " s of it scoring candidates" in line]
    timing = prof.search["timing"]
    assert [line.split(":")[0] for line in lines] == ["scene0", "scene1"]
    assert len(timing["scene_scoring_s"]) == 2
    assert all(0 < scoring <= total for scoring, total in zip(timing["scene_scoring_s"], timing["scene_s"]))
    labels = set(prof.search["candidate_seconds"])
    for line in lines:
        slowest = [item.rsplit(" ", 2)[0] for item in line.split("; slowest: ")[1].split(", ")]
        assert len(slowest) == 3 and set(slowest) <= labels
        assert "(the dense attention they are scored against: " in line
    assert 0 < prof.search["dense_attention_s"] < sum(timing["scene_s"])
    profile_model(toy, toy_scenes(1), sparsity=0.75, adapter=ToyAdapter(), progress=False)
    assert capsys.readouterr().err == ""  # progress=False: silent


def test_profile_model_accepts_scene_forms_and_rejects_others(toy):
    x = toy_scenes(1)[0]
    forms = [[CalibrationScene("mine", (x,))], [((x,), {})], [x]]
    results = [profile_model(toy, form, adapter=ToyAdapter(), progress=False) for form in forms]
    assert results[0].search["calibration"]["scenes"] == ["mine"]
    assert results[0].layers == results[1].layers == results[2].layers
    with pytest.raises(Saf3rError, match="empty"):
        profile_model(toy, [], adapter=ToyAdapter(), progress=False)
    with pytest.raises(Saf3rError, match="calibration scene 0"):
        profile_model(toy, ["images.jpg"], adapter=ToyAdapter(), progress=False)


def test_profile_model_resolves_the_adapter_through_the_registry(toy_registry, toy):
    prof = profile_model(toy, toy_scenes(1), sparsity=0.9, progress=False)
    assert prof.adapter == "toy" and prof.search["sparsity_target"] == 0.9 and prof.search["sparsity"] >= 0.9


def test_patch_recomputes_dino_indices_of_both_sources_per_input(toy_registry, toy):
    """Online adaptation: dino_topk of either source (and q-probe) is indexed per input; a second input gets its own
    indices, not the first input's."""
    specs = [DinoTopK(topk=2, source="dino"), DinoTopK(topk=2, source="qk"), QProbeTopK(stride=8)]
    prof = Profile(adapter="toy", model="toy-tiny", num_heads=2, head_dim=16,
                   layers=[specs[:2], [specs[1], specs[2]]])
    x1, x2 = toy_scenes(2, frames=4)
    dense_out = toy(x2)
    with patch(toy, prof):
        toy(x1)
        after_other = toy(x2)
    with patch(toy, prof):
        fresh = toy(x2)
    assert torch.equal(after_other, fresh)
    assert not torch.allclose(fresh, dense_out)


# ---- calibration ------------------------------------------------------------------------------------------------
def write_images(folder: Path, count: int, size=(64, 48), start=0):
    folder.mkdir(parents=True, exist_ok=True)
    gen = torch.Generator().manual_seed(count)
    for i in range(start, start + count):
        pixels = (torch.rand(size[1], size[0], 3, generator=gen) * 255).to(torch.uint8).numpy()
        Image.fromarray(pixels).save(folder / f"{i:03d}.png")
    return folder


def test_uniform_sample_is_the_original_linspace_floor_rule_and_image_folders(tmp_path):
    assert uniform_sample(list(range(10)), 4) == [0, 3, 6, 9]
    assert uniform_sample(list(range(3)), 8) == [0, 1, 2]
    assert uniform_sample(list(range(5)), 1) == [0]
    # 7 frames -> 5: positions 0, 1.5, 3, 4.5, 6 are rounded down (rounding would give 0, 2, 3, 4, 6).
    assert uniform_sample(list(range(7)), 5) == [0, 1, 3, 4, 6]
    # The case: 200 frames at --frames 128; rounding to nearest picked 63 other frames.
    picked = uniform_sample(list(range(200)), 128)
    assert picked[:4] == [0, 1, 3, 4] and picked[-1] == 199 and len(set(picked)) == 128
    assert sum(p != round(i * 199 / 127) for i, p in enumerate(picked)) == 63
    # One rule: the evaluation datasets keep the same frames.
    assert uniform_frame_indices(200, 128) == picked and uniform_frame_indices(5, 8) == list(range(5))
    with pytest.raises(Saf3rError, match=">= 1"):
        uniform_sample(list(range(5)), 0)
    folder = write_images(tmp_path / "scene", 7)
    (folder / "notes.txt").write_text("not an image")
    assert [p.name for p in list_images(folder)] == [f"{i:03d}.png" for i in range(7)]
    assert find_scenes([folder], max_frames=5) == [("scene", [folder / f"00{i}.png" for i in (0, 1, 3, 4, 6)])]
    with pytest.raises(Saf3rError, match="does not exist"):
        find_scenes([tmp_path / "missing"])
    (tmp_path / "empty").mkdir()
    with pytest.raises(Saf3rError, match="no images"):
        find_scenes([tmp_path / "empty"])


def write_eth3d_scene(root: Path, name: str, image_names: list[str]) -> Path:
    scene = root / name
    write_images(scene / "images", 0)
    for image in image_names:
        Image.new("RGB", (32, 24)).save(scene / "images" / image)
    lines = ["# Image list with two lines of data per image:", "#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME",
             "#   POINTS2D[] as (X, Y, POINT3D_ID)", "# Number of images: n"]
    for i, image in enumerate(reversed(image_names)):  # images.txt order, not file-name order
        lines += [f"{i} 1 0 0 0 0 0 0 0 {image}", "1.0 2.0 -1"]
    (scene / "dslr_calibration_jpg").mkdir()
    (scene / "dslr_calibration_jpg" / "images.txt").write_text("\n".join(lines) + "\n")
    return scene


def test_eth3d_layout_order_and_filtered_views(tmp_path):
    relief = write_eth3d_scene(tmp_path, "relief", ["DSC_0426.JPG", "DSC_0427.JPG", "DSC_0439.JPG"])
    write_eth3d_scene(tmp_path, "courtyard", ["DSC_0001.JPG", "DSC_0002.JPG"])
    write_eth3d_scene(tmp_path, "zzz_extra", ["DSC_0003.JPG"])
    # images.txt order; DSC_0427.JPG is a known-bad relief view of the DA3 benchmark.
    assert [p.name for p in eth3d_scene_images(relief)] == ["DSC_0439.JPG", "DSC_0426.JPG"]
    scenes = find_scenes([tmp_path])  # an ETH3D root: benchmark scene order, then others sorted
    assert [name for name, _ in scenes] == ["courtyard", "relief", "zzz_extra"]
    assert [name for name, _ in find_scenes([relief])] == ["relief"]


def vggt_crop_preprocess(self, model, image_paths, resolution):
    """VGGT's preprocessing (width ``resolution``, centre crop), standing in for the toy adapter's own."""
    from saf3r_vggt.io import preprocess

    return preprocess(image_paths, resolution)


def test_scene_inputs_use_the_adapter_preprocess(tmp_path, toy, monkeypatch):
    paths = list_images(write_images(tmp_path / "imgs", 3, size=(64, 64)))

    class WithPreprocess(ToyAdapter):
        def preprocess(self, model, image_paths, resolution):
            return (torch.zeros(1, len(image_paths), 3, resolution, resolution),), {"marker": True}

    assert scene_inputs(WithPreprocess(), toy, paths, 8)[1] == {"marker": True}
    with pytest.raises(Saf3rError, match=r"'toy' does not implement Adapter\.preprocess"):
        scene_inputs(ToyAdapter(), toy, paths, 28)
    monkeypatch.setattr(ToyAdapter, "preprocess", vggt_crop_preprocess, raising=False)
    calib = load_calibration(ToyAdapter(), toy, [tmp_path / "imgs"], max_frames=2, resolution=28)
    assert len(calib) == 1 and calib[0].args[0].shape == (1, 2, 3, 28, 28)
    assert "at most 2 frames" in calib.description and "imgs:2" in calib.description


# ---- the CLI ------------------------------------------------------------------------------------------------------
def test_cli_profile_with_the_toy_model(toy_registry, tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(ToyAdapter, "build", lambda self, name, weights, device="cpu": self.tiny(), raising=False)
    monkeypatch.setattr(ToyAdapter, "preprocess", vggt_crop_preprocess, raising=False)
    write_images(tmp_path / "a", 16, size=(64, 64))
    write_images(tmp_path / "b", 20, size=(64, 64))
    out = tmp_path / "toy.yaml"
    code = cli_main(["profile", "--model", "toy-tiny", "--weights", "random", "--calib", str(tmp_path / "a"),
                     str(tmp_path / "b"), "--frames", "16", "--resolution", "28", "--sparsity", "0.8",
                     "--out", str(out), "--no-progress"])
    assert code == 0
    prof = Profile.load(out)
    assert prof.search["calibration"]["scenes"] == ["a", "b"] and prof.search["sparsity"] >= 0.8
    assert prof.provenance["weights"] == "random" and prof.provenance["dtype"] == "fp32"
    assert "wrote" in capsys.readouterr().out
    assert cli_main(["profile", "--model", "nope", "--calib", str(tmp_path / "a"), "--out", str(out)]) == 2


@pytest.mark.skipif(importlib.util.find_spec("depth_anything_3") is None,
                    reason="needs depth-anything-3: pip install --no-deps depth-anything-3 && pip install einops "
                           "omegaconf addict safetensors")
def test_cli_profile_da3_small_random_init(tmp_path, capsys):
    if "da3-small" not in {n for a in saf3r.get_registry().adapters.values() for n in a.model_names}:
        pytest.skip("the saf3r da3 adapter (saf3r_da3) is not installed")
    calib = tmp_path / "calib"
    if KITCHEN.is_dir():
        calib.mkdir()
        for image in sorted(KITCHEN.glob("*.jpg"))[:6]:
            (calib / image.name).symlink_to(image)
    else:
        write_images(calib, 6, size=(160, 120))
    out = tmp_path / "da3.yaml"
    assert cli_main(["profile", "--model", "da3-small", "--weights", "random", "--calib", str(calib),
                     "--frames", "6", "--resolution", "112", "--out", str(out), "--no-progress"]) == 0
    prof = Profile.load(out)
    assert (prof.adapter, prof.model, prof.num_layers, prof.num_heads) == ("da3", "da3-small", 4, 6)
    search = prof.search
    assert search["layout"]["num_frames"] == 6 and search["sparsity"] >= 0.85
    assert len(search["nmse"]["chosen"]) == 4 and all(len(row) == 6 for row in search["nmse"]["chosen"])
    assert cli_main(["inspect", str(out)]) == 0
    assert "per-head NMSE" in capsys.readouterr().out


def test_head_chunks_use_the_per_query_bound_only_for_a_per_query_reference():
    # On the GPU q-probe runs its reference (SDPA on each head's kept keys: O(N·D) a head), which was sized as if
    # it held dino_topk's per-query score block: one head per call at 128 frames of 37x37.
    from saf3r_kernels.kinds import KINDS, bytes_per_head, lookup
    n, d = VGGT_128.num_tokens, 64
    flat = 3 * 4 * n * d
    assert bytes_per_head("qprobe_topk", lookup("qprobe_topk").reference, 1, n, d) == flat
    assert bytes_per_head("dino_topk", lookup("dino_topk").reference, 1, n, d) == 2 * 4 * 1024 * n > (1 << 30)
    assert bytes_per_head("dino_topk", lambda *args: None, 1, n, d) == flat  # a fast path
    assert {name for name, kind in KINDS.items() if not kind.per_query} == {  # plugin kinds default to per-query
        "dense", "skip", "stride", "qprobe_topk", "anchor_frame", "own_frame", "broadcast_anchor"}
    search = HeadSearch(1, 16, 64, 0.85, layout=VGGT_128, backend="reference")
    q = torch.empty(1, 16, 0, 64)  # the chunk rule reads only the device
    assert search._heads_per_chunk(QProbeTopK(stride=18), q, 1, n, d) == (1 << 30) // flat == 7
    assert search._heads_per_chunk(DinoTopK(topk=4), q, 1, n, d) == 1
