"""The head-plan dispatcher: head groups, mixed plans vs per-head evaluation, the dense path, input checks."""
import pytest
import torch
import torch.nn.functional as F

from saf3r_kernels.context import ParkedTensors
from saf3r_kernels import (AnchorFrame, BroadcastAnchor, Dense, DinoTopK, HeadGroup, KernelContext, LayerPlan,
                           OwnFrame, QProbeTopK, Skip, Stride, TokenLayout, built_from_qk, run_layer)

LAYOUT = TokenLayout(3, (4, 5), special_before=5, anchor_frame=1)
# Several kinds in one layer, heads of one spec not adjacent.
MIXED = [Stride(3), Dense(), AnchorFrame(), QProbeTopK(topk=9), Stride(3), DinoTopK(topk=2), OwnFrame(), Skip(),
         BroadcastAnchor(), DinoTopK(topk=2), QProbeTopK(topk=9), Stride(4, offset=1)]


def qkv(num_heads, dtype=torch.float32, batch=2, layout=LAYOUT, seed=0):
    gen = torch.Generator().manual_seed(seed)
    q, k, v = (torch.randn(batch, num_heads, layout.num_tokens, 16, generator=gen).to(dtype) for _ in range(3))
    dino = torch.randn(batch, layout.num_frames, layout.num_patches, 8, generator=gen)
    return q, k, v, dino


def test_heads_sharing_a_spec_form_one_group():
    plan = LayerPlan(MIXED)
    assert plan.num_heads == len(MIXED) and not plan.is_dense
    assert HeadGroup(Stride(3), (0, 4)) in plan.groups
    assert HeadGroup(DinoTopK(topk=2), (5, 9)) in plan.groups
    assert HeadGroup(Stride(4, offset=1), (11,)) in plan.groups
    assert sorted(h for g in plan.groups for h in g.heads) == list(range(len(MIXED)))
    assert len(plan.groups) == len(set(MIXED))
    assert LayerPlan([Dense()] * 3).is_dense


@pytest.mark.parametrize("dtype", [torch.float32, torch.bfloat16], ids=str)
def test_mixed_plan_equals_each_head_alone(dtype):
    q, k, v, dino = qkv(len(MIXED), dtype)
    out = run_layer(LayerPlan(MIXED), q, k, v, KernelContext(LAYOUT, dino), backend="reference")
    assert out.shape == v.shape and out.dtype == dtype
    for head, spec in enumerate(MIXED):
        one = [x[:, head:head + 1] for x in (q, k, v)]
        alone = run_layer(LayerPlan([spec]), *one, KernelContext(LAYOUT, dino), backend="reference")
        torch.testing.assert_close(out[:, head:head + 1], alone, rtol=0, atol=0, msg=f"head {head} ({spec.label})")


def test_qk_dino_heads_share_the_first_heads_index():
    """A ``dino_topk(source="qk")`` head uses the Top-K of the first such head of the layer: in a mixed plan, head 2
    equals running head 2 alone with head 0's index cached in the context, not with its own index."""
    specs = [DinoTopK(topk=2, source="qk"), Dense(), DinoTopK(topk=2, source="qk")]
    q, k, v, _ = qkv(3)
    out = run_layer(LayerPlan(specs), q, k, v, KernelContext(LAYOUT), backend="reference")
    shared = KernelContext(LAYOUT)
    run_layer(LayerPlan(specs[:1]), q[:, :1], k[:, :1], v[:, :1], shared, backend="reference")
    assert shared.has(("dino_index", "qk", 2))
    with_first = run_layer(LayerPlan(specs[2:]), q[:, 2:], k[:, 2:], v[:, 2:], shared, backend="reference")
    with_own = run_layer(LayerPlan(specs[2:]), q[:, 2:], k[:, 2:], v[:, 2:], KernelContext(LAYOUT),
                         backend="reference")
    torch.testing.assert_close(out[:, 2:], with_first, rtol=0, atol=0)
    assert not torch.allclose(out[:, 2:], with_own)


@pytest.mark.parametrize("dtype", [torch.float32, torch.float16, torch.bfloat16], ids=str)
def test_dense_plan_is_bitwise_sdpa(dtype):
    q, k, v, _ = qkv(3, dtype)
    out = run_layer(LayerPlan([Dense()] * 3), q, k, v, KernelContext(LAYOUT))
    assert torch.equal(out, F.scaled_dot_product_attention(q, k, v))


def test_sparse_plan_casts_qk_to_v_dtype():
    """Under autocast, LayerNorm q/k norms return fp32 while v is bf16: the sparse path computes as on bf16 q, k."""
    q, k, v, dino = qkv(len(MIXED), torch.bfloat16)
    ctx = lambda: KernelContext(LAYOUT, dino)  # noqa: E731
    mixed = run_layer(LayerPlan(MIXED), q.float(), k.float(), v, ctx(), backend="reference")
    assert mixed.dtype == torch.bfloat16
    assert torch.equal(mixed, run_layer(LayerPlan(MIXED), q, k, v, ctx(), backend="reference"))


def test_head_count_mismatch():
    q, k, v, _ = qkv(3)
    with pytest.raises(ValueError, match="layer plan has 2 heads, the attention input has 3"):
        run_layer(LayerPlan([Dense(), Stride(2)]), q, k, v, KernelContext(LAYOUT))


def test_token_count_mismatch():
    q, k, v, _ = qkv(2)
    other = TokenLayout(2, (4, 5), special_before=5)
    with pytest.raises(ValueError, match=f"{LAYOUT.num_tokens} tokens, the token layout expects "
                                         f"{other.num_tokens}"):
        run_layer(LayerPlan([Dense(), Stride(2)]), q, k, v, KernelContext(other))


def test_unknown_backend():
    q, k, v, _ = qkv(2)
    with pytest.raises(ValueError, match="backend must be 'auto', 'reference' or 'fast', got 'triton'"):
        run_layer(LayerPlan([Stride(2)] * 2), q, k, v, KernelContext(LAYOUT), backend="triton")


def test_fast_backend_on_cpu_tensors_is_an_error():
    q, k, v, _ = qkv(2)
    with pytest.raises(ValueError, match="backend 'fast' needs CUDA tensors"):
        run_layer(LayerPlan([Stride(2)] * 2), q, k, v, KernelContext(LAYOUT), backend="fast")


def test_runs_are_cut_to_at_most_half_the_heads():
    from saf3r_kernels.dispatch import split_runs

    assert split_runs([slice(0, 16)], 8) == [slice(0, 8), slice(8, 16)]
    assert split_runs([slice(0, 3), slice(5, 12)], 4) == [slice(0, 3), slice(5, 9), slice(9, 12)]
    assert split_runs([slice(2, 3)], 1) == [slice(2, 3)]


def test_a_layer_of_one_kind_calls_its_kernel_on_half_the_heads_at_a_time(monkeypatch):
    # Memory: a whole-layer run would hold out, the run's q/k casts and its result at once (above dense SDPA).
    from saf3r_kernels import dispatch

    widths, reference = [], dispatch.implementation

    def recording(kind, tensor, backend):
        fn = reference(kind, tensor, backend)
        return lambda spec, q, k, v, ctx: widths.append(q.shape[1]) or fn(spec, q, k, v, ctx)

    monkeypatch.setattr(dispatch, "implementation", recording)
    q, k, v, dino = qkv(5)
    plan = LayerPlan([Stride(3)] * 5)
    out = run_layer(plan, q, k, v, KernelContext(LAYOUT, dino), backend="reference")
    assert widths == [3, 2]
    monkeypatch.setattr(dispatch, "implementation", reference)
    whole = reference("stride", q, "reference")(Stride(3), q, k, v, KernelContext(LAYOUT, dino))
    torch.testing.assert_close(out, whole, rtol=0, atol=0)


def test_layout_key_sets_live_in_the_input_context():
    # Nothing of one input may stay on the device after its forward (a module-level cache would).
    ctx = KernelContext(LAYOUT)
    q, k, v, _ = qkv(2)
    run_layer(LayerPlan([Stride(3, keep_anchor=True), QProbeTopK(topk=9)]), q, k, v, ctx, backend="reference")
    assert {key[0] if isinstance(key, tuple) else key for key in ctx._keys} == {"static_keys", "extra_keys"}
    built = dict(ctx._keys)
    run_layer(LayerPlan([Stride(3, keep_anchor=True), QProbeTopK(topk=9)]), q, k, v, ctx, backend="reference")
    assert all(ctx._keys[key] is built[key] for key in built)  # built once per input
    ctx.park()
    ctx.release()
    assert ctx._keys.keys() == built.keys()


class _ParkingOnCpu(ParkedTensors):
    """ParkedTensors that treat a float64 CPU tensor as a device tensor and park it as float32, to see the moves."""
    parks = staticmethod(lambda value: value.dtype == torch.float64)
    host_buffer = staticmethod(lambda value: torch.empty(value.shape, dtype=torch.float32))
    restore = staticmethod(lambda host, device: host.double())


def test_parked_tensors_move_out_once_and_come_back_on_use():
    store = _ParkingOnCpu()
    built = []
    index = store.fetch("index", lambda: built.append(1) or torch.arange(6, dtype=torch.float64))
    store.park()
    host = store["index"]
    assert host.dtype == torch.float32 and torch.equal(host, index.float())  # parked: the host copy
    back = store.fetch("index", lambda: built.append(1))
    assert back.dtype == torch.float64 and torch.equal(back, index) and built == [1]  # back on use, not rebuilt
    store.park()
    assert store["index"] is host  # the first host copy serves every later park
    store.clear()
    assert not store and not store._parked and not store._host


def test_a_tuple_of_tensors_parks_its_device_parts_and_comes_back_whole():
    # block mode's union lists are a tuple (tiles, starts, stops, keys): they must not stay on the device either
    store = _ParkingOnCpu()
    lists = (torch.arange(4, dtype=torch.float64), torch.arange(3), torch.zeros(2, dtype=torch.float64))
    store.fetch("lists", lambda: lists)
    store.park()
    parked = store["lists"]
    assert [part.dtype for part in parked] == [torch.float32, torch.int64, torch.float32]
    assert parked[1] is lists[1]  # a part park does not move stays as it is
    back = store.fetch("lists", lambda: None)
    assert isinstance(back, tuple) and [part.dtype for part in back] == [torch.float64, torch.int64, torch.float64]
    assert all(torch.equal(a, b) for a, b in zip(back, lists)) and back[1] is lists[1]
    store.park()
    assert store["lists"] is parked  # the first host copy serves every later park
    store["mixed"] = (torch.ones(1, dtype=torch.float64), "not a tensor")
    store["nothing"] = (torch.arange(2),)
    store.park()
    assert "mixed" not in store._parked and "nothing" not in store._parked


def test_the_context_parks_indices_and_key_sets_and_release_keeps_the_key_sets():
    ctx = KernelContext(LAYOUT)
    ctx._cache, ctx._keys = _ParkingOnCpu(), _ParkingOnCpu()
    ctx.cached("index", lambda: torch.zeros(3, dtype=torch.float64))
    ctx.keys("tiles", lambda: torch.ones(4, dtype=torch.float64))
    ctx.park()
    assert ctx._cache["index"].dtype == ctx._keys["tiles"].dtype == torch.float32
    assert ctx.keys("tiles", lambda: None).dtype == torch.float64
    ctx.release()
    assert not ctx._cache and "tiles" in ctx._keys


@pytest.mark.parametrize("spec", [Dense(), Stride(4), QProbeTopK(topk=8), AnchorFrame(), OwnFrame(), BroadcastAnchor(),
                                  DinoTopK(topk=4), DinoTopK(topk=4, source="qk", mode="block", block=8)],
                         ids=lambda spec: spec.label)
def test_a_head_reads_an_index_exactly_when_its_kind_needs_one(spec):
    assert (spec.index_key is not None) == spec.needs_dino_index


def test_dino_heads_share_an_index_by_source_and_topk_only():
    assert DinoTopK(topk=4, mode="block", block=8).index_key == DinoTopK(topk=4, special_stride=3).index_key
    keys = {DinoTopK(topk=4).index_key, DinoTopK(topk=4, source="qk").index_key, DinoTopK(topk=8, source="qk").index_key}
    assert len(keys) == 3


def test_only_qk_source_indices_are_built_from_a_heads_qk():
    assert built_from_qk(DinoTopK(topk=8, source="qk", mode="block").index_key)
    assert not built_from_qk(DinoTopK(topk=8).index_key)
    assert not built_from_qk(Stride(4).index_key) and not built_from_qk(None)


def test_every_kind_gives_under_the_callers_bf16_autocast_what_it_gives_without():
    """A patched layer runs inside the model's autocast. Kernels that compute in fp32 on purpose (q-probe's selection
    scores, broadcast_anchor's logits, the per-query reference's) keep doing so under it, so a bf16 layer's output
    is bitwise the one without autocast (a bf16 product there flipped q-probe's Top-K and rounded the logits). The
    reference of every kind, and the fast path of those that run on the CPU (all but Triton's dino_topk)."""
    from saf3r_kernels import fast

    q, k, v, dino = qkv(len(MIXED), torch.bfloat16)
    fast_paths = {BroadcastAnchor: fast.broadcast_anchor, Stride: fast.shared_keys, AnchorFrame: fast.shared_keys,
                  OwnFrame: fast.own_frame}
    runs = {"reference": lambda ctx: run_layer(LayerPlan(MIXED), q, k, v, ctx, backend="reference")}
    for head, spec in enumerate(MIXED):
        if type(spec) in fast_paths:
            runs[f"fast {spec.label}"] = lambda ctx, h=head, s=spec: fast_paths[type(s)](
                s, *(x[:, h:h + 1] for x in (q, k, v)), ctx)
    for name, run in runs.items():
        plain = run(KernelContext(LAYOUT, dino))
        with torch.autocast("cpu", dtype=torch.bfloat16):
            under = run(KernelContext(LAYOUT, dino))
        torch.testing.assert_close(under, plain, rtol=0, atol=0, msg=name)
