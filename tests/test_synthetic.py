"""Planted-structure study: the generator plants what it says, each kernel recovers its own head type, the profiler
assigns planted heads to their kernel family within the budget, and the DINO index sources behave as measured.

Measured on the defaults (gap 30, 16 frames of 1 + 8x8 tokens, head_dim 64; torch 2.13 CPU): NMSE of the family
kernel on its type ~1e-12 or below for anchor / fixed_position / own_frame / vertical / correspondence, and
1.1e-3 .. 3.4e-3 for stride on scanning heads; a kernel of a wrong family is >= 1 on the structured types, and on
scanning heads 1.3x (q-probe, the same key count chosen by q̄·k) to 5x the stride's NMSE. The thresholds below keep
margins of 10x on the structured types.
"""
import math

import pytest
import torch

from saf3r_adapters import Saf3rError
from saf3r_adapters.profiling.synthetic import (FAMILY_OF_KIND, FAMILY_OF_TYPE, HEAD_TYPES, confusion, family_accuracy,
                                      mixed_head_types, planted_scene, profile_planted, source_study)
from saf3r_kernels import (AnchorFrame, BroadcastAnchor, Dense, DinoTopK, KernelContext, LayerPlan, OwnFrame,
                           QProbeTopK, Stride, run_layer)

EXACT = 1e-9  # planted structure with a logit gap of 30: the family kernel is exact up to rounding
SCANNING = 3e-2  # stride on diffuse heads: a sampling error
WRONG = 0.05  # a kernel of another family


@pytest.fixture(scope="module")
def one_of_each():
    return planted_scene([list(HEAD_TYPES)], seed=3)


@pytest.fixture(scope="module")
def mixed():
    types = mixed_head_types(2, 2, seed=0)
    return types, planted_scene(types, seed=0)


def head_nmse(scene, layer, head, spec):
    q, k, v = (x[:, head:head + 1] for x in scene.layers[layer])
    ctx = KernelContext(scene.layout, scene.dino_features)
    dense = run_layer(LayerPlan([Dense()]), q, k, v, ctx)
    out = run_layer(LayerPlan([spec]), q, k, v, ctx)
    return float((out - dense).square().sum() / dense.square().sum())


def test_generator_plants_correspondences_and_shapes(one_of_each):
    scene = one_of_each
    lay = scene.layout
    assert (lay.num_frames, lay.grid, lay.special_before) == (16, (8, 8), 1)
    q, k, v = scene.layers[0]
    assert q.shape == k.shape == v.shape == (1, len(HEAD_TYPES), lay.num_tokens, 64)
    assert scene.dino_features.shape == (1, 16, 64, 64)
    s, p = lay.num_frames, lay.num_patches
    # Matches: the match of (f, p) in frame f is p itself, and matching is symmetric.
    frames = torch.arange(s)
    assert torch.equal(scene.matches[frames, :, frames], torch.arange(p).expand(s, p))
    f, patch, g = 3, 17, 9
    assert scene.matches[g, scene.matches[f, patch, g], f] == patch
    # The DINO features' nearest patch in every frame is the match (low noise).
    feats = torch.nn.functional.normalize(scene.dino_features[0], dim=-1)
    nearest = torch.einsum("pc,gqc->pgq", feats[f], feats).argmax(-1)  # [P, S]
    assert torch.equal(nearest, scene.matches[f])


def test_generator_rejects_bad_arguments():
    with pytest.raises(ValueError, match="unknown head type"):
        planted_scene([["anchor", "diagonal"]])
    with pytest.raises(ValueError, match="head_dim"):
        planted_scene([["anchor"]], num_frames=16, head_dim=16)


@pytest.mark.parametrize("planted, spec, bound", [
    ("anchor", AnchorFrame(), EXACT),
    ("fixed_position", BroadcastAnchor(), EXACT),
    ("fixed_position", OwnFrame(), EXACT),
    ("own_frame", OwnFrame(), EXACT),
    ("vertical", QProbeTopK(topk=16), EXACT),
    ("correspondence", DinoTopK(topk=4, source="dino"), EXACT),
    ("correspondence", DinoTopK(topk=4, source="qk"), EXACT),
    ("scanning", Stride(14), SCANNING),
])
def test_each_kernel_recovers_its_head_type(one_of_each, planted, spec, bound):
    head = HEAD_TYPES.index(planted)
    nmse = head_nmse(one_of_each, 0, head, spec)
    assert nmse < bound
    # ... and kernels of the other families do not.
    if planted == "scanning":
        for other in (AnchorFrame(), OwnFrame(), BroadcastAnchor(), QProbeTopK(stride=14), DinoTopK(topk=4)):
            assert head_nmse(one_of_each, 0, head, other) > 1.1 * nmse, other.label
    else:
        others = {"position": Stride(14, keep_anchor=False), "vertical": Stride(14), "correspondence": Stride(14)}
        assert head_nmse(one_of_each, 0, head, others[FAMILY_OF_TYPE[planted]]) > WRONG


def test_profiler_assigns_planted_families_within_budget(mixed):
    types, scene = mixed
    prof = profile_planted([scene], sparsity=0.85)
    search = prof.search
    assert family_accuracy(prof, types) >= 0.9, confusion(prof, types)
    # Never over the budget: every head's kernel costs at most the baseline, so the sparsity meets the target.
    budget = search["budget_flops_per_head"]
    assert all(spec.flops(scene.layout, 64) <= budget for heads in prof.layers for spec in heads)
    assert prof.sparsity(scene.layout, 64) >= 0.85
    assert math.isclose(search["sparsity"], prof.sparsity(scene.layout, 64), rel_tol=1e-5)
    chosen, baseline = search["nmse"]["chosen"], search["nmse"]["baseline"]
    for layer in range(len(prof.layers)):
        assert sum(chosen[layer]) <= sum(baseline[layer])
        assert all(c <= b for c, b in zip(chosen[layer], baseline[layer]))
    # Every chosen kind belongs to some family; the confusion table counts every head once.
    table = confusion(prof, types)
    assert sum(sum(c.values()) for c in table.values()) == 24
    assert set(FAMILY_OF_KIND) >= {k for c in table.values() for k in c}


@pytest.mark.parametrize("sparsity", [0.75, 0.95])
def test_profiler_keeps_the_budget_at_other_sparsities(one_of_each, sparsity):
    prof = profile_planted([one_of_each], sparsity=sparsity)
    assert prof.sparsity(one_of_each.layout, 64) >= sparsity
    costs = {c["name"]: c["flops"] for c in prof.search["candidates"]}
    assert max(costs.values()) == costs[prof.search["baseline"]] <= 1 - sparsity + 1e-6


def test_profiling_is_deterministic(one_of_each):
    a = profile_planted([one_of_each], sparsity=0.85)
    b = profile_planted([one_of_each], sparsity=0.85)
    assert a.layers == b.layers and a.search["nmse"] == b.search["nmse"]


def test_profile_planted_rejects_an_unreachable_sparsity(one_of_each):
    with pytest.raises(Saf3rError, match="sparsity"):
        profile_planted([one_of_each], sparsity=1.0)


def test_dino_source_study_measures_the_trade_off():
    """DINO features win when the first head's q·k is noisy and DINO is clean; the first head's q·k wins when
    DINO is noisy; each head's own q·k is a lower bound of both."""
    types = [["correspondence"] * 2]
    noisy_qk = source_study(planted_scene(types, gap=12.0, dino_noise=0.5, qk_noise=3.0, seed=1))
    noisy_dino = source_study(planted_scene(types, gap=12.0, dino_noise=2.0, qk_noise=0.0, seed=1))
    assert noisy_qk["dino"] < noisy_qk["qk_first"]
    assert noisy_dino["qk_first"] < noisy_dino["dino"]
    for result in (noisy_qk, noisy_dino):
        assert result["qk_own"] <= min(result["dino"], result["qk_first"]) + 1e-9
