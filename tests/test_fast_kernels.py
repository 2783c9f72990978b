"""Every kind's fast path against the float64 oracle (:mod:`saf3r_kernels.oracle`) with flash-attention's 2× rule
(error at most twice the same-dtype baseline's, + 1e-6), on CPU.

The pure-PyTorch fast paths are called directly on CPU tensors in fp32 and fp16. The Triton kernels run under the Triton
interpreter (``TRITON_INTERPRET=1``) in child processes — the variable must be set before Triton is imported, and
setting it here would change every other test module of the pytest process — in fp32 and fp16 (the interpreter's
bf16 ``tl.dot`` is wrong). Each child runs this file as a script and prints one JSON line per case
(``interpreter_child.py``).
"""
from __future__ import annotations

import os

import pytest
import torch

import interpreter_child
from saf3r_kernels import (KINDS, AnchorFrame, BroadcastAnchor, Dense, DinoTopK, KernelContext, OwnFrame,
                           QProbeTopK, Skip, Stride, TokenLayout, oracle, reference)

# Small layouts: special tokens before and after the patches, and one with global tokens (MapAnything-like).
LAYOUTS = {
    "vggt_like": TokenLayout(num_frames=3, grid=(4, 6), special_before=2, special_after=1),
    "global_tokens": TokenLayout(num_frames=2, grid=(3, 5), special_before=1, global_tokens=2, anchor_frame=1),
}

TORCH_CASES = [
    Dense(), Skip(),
    Stride(stride=4), Stride(stride=3, offset=2, keep_special=False, keep_anchor=False),
    Stride(stride=5, keep_anchor=False),
    AnchorFrame(), AnchorFrame(keep_special=False),
    QProbeTopK(stride=4), QProbeTopK(topk=7, keep_special=False, keep_anchor=False), QProbeTopK(stride=3, keep_anchor=False),
    OwnFrame(), BroadcastAnchor(),
]


def _qkv(layout, batch=2, heads=3, dim=16, dtype=torch.float32, seed=0):
    gen = torch.Generator().manual_seed(seed)
    return [torch.randn(batch, heads, layout.num_tokens, dim, generator=gen).to(dtype) for _ in range(3)]


def _two_x(spec, layout, q, k, v, out, local_index=None):
    """``(error, baseline error)`` of ``out`` against the float64 oracle; the baseline is the oracle's computation
    in q's dtype (q·k and p·v in that dtype, softmax in fp32)."""
    exact = oracle.attention(spec, layout, q.double(), k.double(), v.double(), local_index=local_index)
    baseline = oracle.attention(spec, layout, q, k, v, local_index=local_index, dtype=q.dtype)
    return oracle.relative_error(out, exact), oracle.relative_error(baseline, exact)


def _within_2x(error, baseline):
    return error <= 2 * baseline + 1e-6


def test_every_kind_has_fast_path_cases():
    """A new built-in kind must come with cases here (and a definition in the oracle)."""
    assert {spec.kind for spec in TORCH_CASES} | {DinoTopK.kind} == set(KINDS)


@pytest.mark.parametrize("sparse_sdpa", ["default", "flash", "per_head"])
@pytest.mark.parametrize("dtype", [torch.float32, torch.float16], ids=lambda d: str(d).split(".")[-1])
@pytest.mark.parametrize("layout_name", sorted(LAYOUTS))
@pytest.mark.parametrize("spec", TORCH_CASES, ids=lambda s: s.label)
def test_torch_fast_paths_against_the_oracle(spec, layout_name, dtype, sparse_sdpa, monkeypatch):
    from saf3r_kernels import fast  # noqa: F401  (fills in the kinds' fast paths)

    monkeypatch.setenv("SAF3R_SPARSE_SDPA", sparse_sdpa)

    layout = LAYOUTS[layout_name]
    q, k, v = _qkv(layout, dtype=dtype)
    out = KINDS[spec.kind].fast(spec, q, k, v, KernelContext(layout))
    assert out.shape == v.shape and out.dtype == v.dtype
    error, baseline = _two_x(spec, layout, q, k, v, out)
    assert _within_2x(error, baseline), f"{error:.3g} > 2 × {baseline:.3g} + 1e-6"


def test_chunked_qprobe_scores_are_the_column_mean_of_qk(monkeypatch):
    from saf3r_kernels import indices

    monkeypatch.setattr(indices, "QPROBE_CHUNK", 7)  # several chunks and a short last one
    layout = LAYOUTS["vggt_like"]
    q, k, _ = _qkv(layout, dtype=torch.float16)
    column_mean = (q.float() @ k.float().transpose(-1, -2)).mean(dim=2)
    assert torch.allclose(indices.qprobe_scores(q, k), column_mean, rtol=1e-5, atol=1e-4)


@pytest.mark.parametrize("block", [5, 8, 24, 100])
def test_union_lists_block_mode_matches_reference_membership(block):
    from saf3r_kernels import fast

    layout = LAYOUTS["vggt_like"]
    b, s, p, topk = 2, layout.num_frames, layout.num_patches, 3
    local = torch.stack([torch.randperm(p)[:topk] for _ in range(b * s * p * s)]).view(b, s * p, s, topk)
    global_index = (local + layout.patch_index()[:, 0].view(1, 1, s, 1)).flatten(2)
    block = min(block, p)
    members, block_of = reference.block_members(global_index, layout, block)
    lists = layout.patch_groups(block)
    start, stop, keys = fast.union_lists(local, lists, layout)
    assert members.shape[1] == lists.shape[0]
    assert torch.equal(block_of[lists[:, 0]], torch.arange(lists.shape[0]))  # one numbering of the blocks
    for batch in range(b):
        for g in range(lists.shape[0]):
            listed = keys[start[batch, g]:stop[batch, g]].long()
            assert torch.equal(listed, members[batch, g].nonzero().flatten())


def test_an_unknown_token_schedule_is_one_clear_error(monkeypatch):
    from saf3r_kernels import fast

    monkeypatch.setenv("SAF3R_DINO_SCHEDULE", "fastest")
    with pytest.raises(ValueError, match="SAF3R_DINO_SCHEDULE='fastest': expected one of block_diagonal, shared"):
        fast.token_schedule()
    monkeypatch.delenv("SAF3R_DINO_SCHEDULE")
    assert fast.token_schedule() == "block_diagonal"
    assert tuple(fast.TOKEN_SCHEDULE_TILES) == fast.TOKEN_SCHEDULES  # every schedule has its query tile


def test_a_setting_used_for_a_block_is_the_callers_again_after_it(monkeypatch):
    """``choices.using``: set for the block, then back to the earlier value, or unset where it was, also when the
    block raises."""
    from saf3r_kernels import choices

    monkeypatch.setenv(choices.DINO_SCHEDULE, "shared_keys")
    monkeypatch.delenv(choices.DINO_BLOCK_KERNEL, raising=False)
    with pytest.raises(RuntimeError, match="inside"):
        with choices.using({choices.DINO_SCHEDULE: "shared_keys_64", choices.DINO_BLOCK_KERNEL: "lists"}):
            assert (choices.read(choices.DINO_SCHEDULE), choices.read(choices.DINO_BLOCK_KERNEL)) == (
                "shared_keys_64", "lists")
            raise RuntimeError("inside")
    assert os.environ[choices.DINO_SCHEDULE] == "shared_keys" and choices.DINO_BLOCK_KERNEL not in os.environ


def test_the_block_kernel_follows_its_variable_and_a_bad_one_is_one_clear_error(monkeypatch):
    """``auto`` (unset) runs blocks of ``UNION_TILES`` on the union schedule and others on lists, after clamping
    to a frame; ``union`` / ``lists`` name one kernel for every block size."""
    from saf3r_kernels import fast

    layout = TokenLayout(num_frames=2, grid=(4, 8))  # 32 patches a frame: a block of 64 clamps to 32
    block16, block64 = (DinoTopK(topk=2, mode="block", block=b, source="qk") for b in (16, 64))
    monkeypatch.delenv("SAF3R_DINO_BLOCK_KERNEL", raising=False)
    assert fast.UNION_TILES == (16,)
    assert (fast.block_kernel(block16, layout), fast.block_kernel(block64, layout)) == ("union", "lists")
    for choice in ("union", "lists"):
        monkeypatch.setenv("SAF3R_DINO_BLOCK_KERNEL", choice)
        assert {fast.block_kernel(spec, layout) for spec in (block16, block64)} == {choice}
    monkeypatch.setenv("SAF3R_DINO_BLOCK_KERNEL", "tiles")
    with pytest.raises(ValueError, match="SAF3R_DINO_BLOCK_KERNEL='tiles': expected one of auto, union, lists"):
        fast.block_kernel(block16, layout)


def test_sparse_sdpa_choice_picks_the_backends_and_rejects_an_unknown_one(monkeypatch):
    """``flash`` turns cuDNN off for the kernels' SDPA calls (it plans per shape); ``per_head`` keeps it, one call per
    head; ``torch`` leaves torch's choice; ``default`` is ``flash`` for a forward of up to ``SMALL_FORWARD_TOKENS``
    tokens and ``torch`` above it or where no token count is given."""
    from saf3r_kernels import attend as attend_module

    seen = []
    real = attend_module.F.scaled_dot_product_attention

    def recording(q, k, v):
        seen.append((torch.backends.cuda.cudnn_sdp_enabled(), q.shape[1]))
        return real(q, k, v)

    monkeypatch.setattr(attend_module.F, "scaled_dot_product_attention", recording)
    q, k, v = torch.randn(3, 1, 3, 5, 8).unbind(0)
    small, large = attend_module.SMALL_FORWARD_TOKENS, attend_module.SMALL_FORWARD_TOKENS + 1
    for choice, tokens, calls in (("torch", None, [(True, 3)]), ("torch", small, [(True, 3)]),
                                  ("flash", large, [(False, 3)]), ("per_head", small, [(True, 1)] * 3),
                                  ("default", None, [(True, 3)]), ("default", small, [(False, 3)]),
                                  ("default", large, [(True, 3)])):
        seen.clear()
        monkeypatch.setenv("SAF3R_SPARSE_SDPA", choice)
        out = attend_module.attend(q, k, v, tokens)
        # per_head: each head's own call, so the same math per head; bitwise on this CPU's SDPA
        assert torch.equal(out, real(q, k, v)) if calls[0][0] else torch.allclose(out, real(q, k, v))
        assert seen == calls, (choice, tokens)
        assert attend_module.backend_choice(tokens) == ("flash" if not calls[0][0] else
                                                        "per_head" if choice == "per_head" else "torch")
    with torch.autocast("cpu", dtype=torch.bfloat16):  # per_head's output takes the dtype autocast gives
        monkeypatch.setenv("SAF3R_SPARSE_SDPA", "per_head")
        out = attend_module.attend(q, k, v)
        assert out.dtype == torch.bfloat16 and torch.equal(out, real(q, k, v))
    assert torch.backends.cuda.cudnn_sdp_enabled()  # restored after the call
    monkeypatch.setenv("SAF3R_SPARSE_SDPA", "cudnn")
    with pytest.raises(ValueError, match="SAF3R_SPARSE_SDPA='cudnn': expected one of default, torch, flash, per_head"):
        attend_module.attend(q, q, q)


def test_sparse_sdpa_choice_is_saf3rs_inside_a_models_backend_restriction(monkeypatch):
    """Inside a model's ``sdpa_kernel`` (π³ allows flash alone for bf16), ``torch``, ``per_head`` and ``default``
    (here without a token count: torch's choice) allow every backend again for the kept keys, ``flash`` keeps cuDNN
    off, and the model's restriction is back after the call."""
    from torch.nn.attention import SDPBackend, sdpa_kernel

    from saf3r_kernels import attend as attend_module

    seen = []
    real = attend_module.F.scaled_dot_product_attention

    def recording(q, k, v):
        cuda = torch.backends.cuda
        seen.append((cuda.cudnn_sdp_enabled(), cuda.flash_sdp_enabled(), cuda.mem_efficient_sdp_enabled(),
                     cuda.math_sdp_enabled()))
        return real(q, k, v)

    monkeypatch.setattr(attend_module.F, "scaled_dot_product_attention", recording)
    q, k, v = torch.randn(3, 1, 2, 5, 8).unbind(0)
    expected = {"default": [(True,) * 4], "torch": [(True,) * 4], "per_head": [(True,) * 4] * 2,
                "flash": [(False, True, True, True)]}
    for choice, calls in expected.items():
        seen.clear()
        monkeypatch.setenv("SAF3R_SPARSE_SDPA", choice)
        with sdpa_kernel(SDPBackend.FLASH_ATTENTION):
            attend_module.attend(q, k, v)
            assert not torch.backends.cuda.cudnn_sdp_enabled() and not torch.backends.cuda.math_sdp_enabled()
        assert seen == calls, choice
    assert torch.backends.cuda.cudnn_sdp_enabled() and torch.backends.cuda.math_sdp_enabled()


def test_a_short_warmup_runs_its_kept_keys_on_flash_unless_the_choice_plans_nothing_per_shape(monkeypatch):
    """What a warm-up on fewer frames than the scene runs its kept keys with: flash for the cuDNN choices (their
    plans would be for shapes the scene never calls), the choice itself for flash and 8bit; the environment's by
    default, a bad value the same error as the kernels'."""
    from saf3r_kernels.attend import short_warmup_choice

    assert {c: short_warmup_choice(c) for c in ("default", "torch", "per_head", "flash", "8bit")} == {
        "default": "flash", "torch": "flash", "per_head": "flash", "flash": "flash", "8bit": "8bit"}
    monkeypatch.delenv("SAF3R_SPARSE_SDPA", raising=False)
    assert short_warmup_choice() == "flash"
    monkeypatch.setenv("SAF3R_SPARSE_SDPA", "8bit")
    assert short_warmup_choice() == "8bit"
    monkeypatch.setenv("SAF3R_SPARSE_SDPA", "cudnn")
    with pytest.raises(ValueError, match="SAF3R_SPARSE_SDPA='cudnn': expected one of"):
        short_warmup_choice()


def test_per_head_views_are_bshd_with_a_head_stride_of_d():
    """What ``TORCH_CUDNN_SDPA_AVOID_RECOMPILE=1`` needs of q, k, v to key cuDNN's plans on rounded lengths: BSHD in
    memory (``x.transpose(1, 2).is_contiguous()``) and no stride that holds the exact length. A head's slice of a
    gathered K (or of q) gets it as a view of the same memory; a strided view of the keys (a stride kernel's
    ``k[:, :, ::s]``) is left as it is (not BSHD: torch keeps its exact-shape plans there)."""
    from saf3r_kernels.attend import one_head

    x = torch.randn(1, 3, 7, 8)
    for h in range(3):
        head = one_head(x, h)
        assert head.shape == (1, 1, 7, 8) and head.stride()[1:] == (8, 8, 1) and head.data_ptr() == x[:, h].data_ptr()
        assert head.transpose(1, 2).is_contiguous() and torch.equal(head, x[:, h:h + 1])
    frames = x[:, :, :6].unflatten(2, (2, 3)).transpose(1, 2).flatten(0, 1)  # own_frame's [B·S, H, T, D] view
    assert one_head(frames, 1).transpose(1, 2).is_contiguous() and one_head(frames, 1).stride()[1:] == (8, 8, 1)
    strided = one_head(x[:, :, ::2], 0)
    assert strided.stride() == x[:, :1, ::2].stride() and not strided.transpose(1, 2).is_contiguous()
    assert one_head(x[:, :, :1], 2).stride()[1:] == (8, 8, 1)  # one key: its row stride addresses nothing either


def test_per_head_on_the_reference_own_frame_is_bitwise_the_batched_call(monkeypatch):
    # The reference own_frame attends [B, H, S, T, D]: per_head loops over its frames (dim -3), one_head's views
    # included; the same math per slice.
    layout = TokenLayout(4, (3, 3), special_before=2)
    q, k, v = torch.randn(3, 1, 2, layout.num_tokens, 8, generator=torch.Generator().manual_seed(0)).unbind(0)
    outputs = []
    for choice in ("default", "per_head"):
        monkeypatch.setenv("SAF3R_SPARSE_SDPA", choice)
        outputs.append(reference.own_frame(OwnFrame(), q, k, v, KernelContext(layout)))
    assert torch.equal(*outputs)


def test_block_diagonal_schedule_takes_only_its_own_tile_size():
    pytest.importorskip("triton", reason="Triton kernels need triton (pip install 'saf3r[fast]')")
    from saf3r_kernels import fast, triton_dino

    layout = LAYOUTS["vggt_like"]
    q, k, v = _qkv(layout)
    index = torch.zeros(2, layout.num_frames * layout.num_patches, layout.num_frames, 2, dtype=torch.int16)
    with pytest.raises(ValueError, match="block-diagonal schedule takes tiles of 16 queries, got 64"):
        triton_dino.query_attention(q, k, v, torch.zeros_like(v), fast._query_tiles(layout, q.device, 64), index,
                                    layout.num_patches, layout.tokens_per_frame, layout.special_before,
                                    torch.empty(0, dtype=torch.int32))


# ---- Triton kernels under the interpreter (child process) -------------------------------------------------------
DINO_SPECS = [
    DinoTopK(topk=3, source="qk", keep_special=False),
    DinoTopK(topk=2, source="qk", special_stride=2),
    DinoTopK(topk=3, mode="block", block=8, source="qk"),
    DinoTopK(topk=3, mode="block", block=16, source="qk"),  # the union schedule (where a frame has ≥ 16 patches)
    DinoTopK(topk=2, mode="block", block=20, source="qk", keep_special=False, special_stride=3),
    DinoTopK(topk=2, mode="block", block=200, source="qk"),  # a block larger than a frame
]
TOPK_CHANNELS = (16, 40, 96)  # one dot chunk, a masked partial chunk, two chunks


def _dino_case(spec, layout, dtype, heads=2, features=None):
    """``(error, baseline error)`` of the fast dino_topk (Triton) against the float64 oracle over the per-frame
    index the kernel used."""
    from saf3r_kernels import fast

    q, k, v = _qkv(layout, batch=2 if features is None else 1, heads=heads, dtype=dtype, seed=1)
    ctx = KernelContext(layout, dino_features=features)
    out = fast.dino_topk(spec, q, k, v, ctx)
    return _two_x(spec, layout, q, k, v, out, local_index=fast.dino_local_index(spec, q, k, ctx))


def _with_env(variable: str, value: str, case, *args):
    """``case(*args)`` with ``$variable`` set to ``value`` (the kernels' choices: ``SAF3R_DINO_SCHEDULE``,
    ``SAF3R_DINO_BLOCK_KERNEL``), the caller's value restored."""
    from saf3r_kernels import choices

    with choices.using({variable: value}):
        return case(*args)


def _block_union_builds_no_lists_case():
    """0.0 if block mode of a :data:`fast.UNION_TILES` size runs without building union lists, and another size
    builds them."""
    from saf3r_kernels import fast

    layout = TokenLayout(num_frames=2, grid=(4, 8), special_before=1)
    q, k, v = _qkv(layout, batch=1, heads=1, seed=2)
    built = []
    for block in (16, 12):
        ctx = KernelContext(layout)
        fast.dino_topk(DinoTopK(topk=2, mode="block", block=block, source="qk"), q, k, v, ctx)
        built.append(ctx.has(("fast_dino_lists", "qk", 2, block)))
    return 0.0 if built == [False, True] else 1.0


def _query_attention_case(layout, dtype, topk, with_extra, shared_keys=False, coherent=False, tile=None, heads=2):
    """``(kernel error, same-dtype baseline error)`` against the float64 oracle for token-mode attention over a
    given per-frame index, patch rows only: random distinct keys per query and frame, or (``coherent``) patch p's
    keys ``p .. p + K - 1`` in every frame, so that neighbouring queries share most of them. ``tile``: queries per
    tile (default the kernel's 16); two batch elements of ``heads`` heads."""
    from saf3r_kernels import fast, triton_dino

    gen = torch.Generator().manual_seed(topk)
    q, k, v = (x * 2 for x in _qkv(layout, batch=2, heads=heads, dim=32, dtype=dtype, seed=3))
    s, p = layout.num_frames, layout.num_patches
    if coherent:
        own = (torch.arange(s * p) % p).view(1, s * p, 1, 1) + torch.arange(topk).view(1, 1, 1, topk)
        index = (own % p).expand(2, s * p, s, topk).to(torch.int16).contiguous()
    else:
        index = torch.rand(2, s * p, s, p, generator=gen).argsort(-1)[..., :topk].to(torch.int16).contiguous()
    extra = layout.special_index(torch.device("cpu")) if with_extra else torch.empty(0, dtype=torch.long)
    out = torch.zeros_like(v)
    triton_dino.query_attention(q, k, v, out, fast._query_tiles(layout, torch.device("cpu"), tile), index, p,
                                layout.tokens_per_frame, layout.special_before, extra.to(torch.int32),
                                shared_keys=shared_keys)
    patch = layout.patch_index(torch.device("cpu")).flatten()
    keys = (index.long() + layout.patch_index(torch.device("cpu"))[:, 0].view(1, 1, s, 1)).flatten(2)
    allowed = torch.zeros(2, s * p, layout.num_tokens, dtype=torch.bool).scatter_(2, keys, True)
    allowed[:, :, extra] = True
    qp = q[:, :, patch]
    exact = oracle.masked_attention(qp.double(), k.double(), v.double(), allowed[:, None])
    baseline = oracle.masked_attention(qp, k, v, allowed[:, None], dtype)
    return oracle.relative_error(out[:, :, patch], exact), oracle.relative_error(baseline, exact)


def _topk_case(channels, dtype, p=37, topk=5):
    """Share of the fused kernel's per-frame Top-K indices that differ from a float64 stable sort (ties to the lower
    index). Integer features: every similarity is exact in the kernel's fp32 sums and there are many exact ties."""
    from saf3r_kernels import triton_dino

    gen = torch.Generator().manual_seed(channels)
    s = 3
    feats = torch.randint(-3, 4, (2, s * p, channels), generator=gen).to(dtype)
    got = triton_dino.per_frame_topk(feats, s, p, p, 0, topk)
    sim = (feats.double() @ feats.double().transpose(1, 2)).unflatten(2, (s, p))  # [B, S·P, S, P]
    want = sim.neg().sort(dim=-1, stable=True).indices[..., :topk]
    return (got.long() != want).float().mean().item()


def _topk_float_case(dtype):
    """Share of the fused kernel's indices that differ from ``indices.per_frame_topk`` (torch.topk of the fp32
    similarities) on random normal features: only where two similarities agree in 16 mantissa bits may they differ."""
    from saf3r_kernels import indices, triton_dino

    gen = torch.Generator().manual_seed(3)
    s, p, c = 3, 150, 40
    feats = torch.randn(1, s * p, c, generator=gen).to(dtype)
    got = triton_dino.per_frame_topk(feats, s, p, p, 0, 4)
    want = indices.per_frame_topk(feats.float(), feats.float().view(1, s, p, c), 4)
    return (got.long() != want).float().mean().item()


def _topk_near_tie_case():
    """Similarities that agree in their 16 highest mantissa bits tie (to the lower index); one more bit apart, the
    larger wins: 0.0 when both hold."""
    from saf3r_kernels import triton_dino

    rows = torch.zeros(1, 8, 16)  # one frame of 8 patches; patch 0's similarities to them: the first channel
    rows[0, :, 0] = -1.0
    rows[0, 0, 0] = rows[0, 2, 0] = 1.0
    rows[0, 5, 0] = 1.0 + 2.0 ** -20  # 2^-20 above 1: a tie with patches 0 and 2, after them
    rows[0, 6, 0], rows[0, 7, 0] = 0.5, 0.5 + 2.0 ** -15  # 2^-15 apart at 0.5: 7 is the larger
    got = triton_dino.per_frame_topk(rows, 1, 8, 8, 0, 4)
    return 0.0 if got[0, 0, 0].tolist() == [0, 2, 5, 7] else 1.0


def _index_rows_case():
    """The index lives in contiguous rows padded to 16 entries, and a contiguous copy of them (what parking in host
    memory and back makes) has the same strides: 0.0 when all holds."""
    from saf3r_kernels import triton_dino

    gen = torch.Generator().manual_seed(5)
    s, p = 3, 37  # S·K = 15: padded to 16
    feats = torch.randn(1, s * p, 16, generator=gen)
    rows = triton_dino.per_frame_topk_rows(feats, s, p, p, 0, 5)
    moved = triton_dino.index_view(rows.clone().contiguous(), s, 5)
    view = triton_dino.index_view(rows, s, 5)
    ok = (rows.is_contiguous() and rows.shape[-1] % 16 == 0 and moved.stride() == view.stride()
          and torch.equal(view, triton_dino.per_frame_topk(feats, s, p, p, 0, 5)))
    return 0.0 if ok else 1.0


def _interpreter_cases():
    """``(name, thunk, bound)``: the thunk returns an error the case must keep at or under ``bound``; with bound
    ``"2x"`` it returns ``(error, baseline error)`` against the float64 oracle."""
    cases = []
    for dtype in (torch.float32, torch.float16):
        tag = str(dtype).split(".")[-1]
        for layout_name, layout in LAYOUTS.items():
            for spec in DINO_SPECS:
                cases.append((f"dino_{spec.label}-{layout_name}-{tag}",
                              lambda spec=spec, layout=layout, dtype=dtype: _dino_case(spec, layout, dtype), "2x"))
        layout = LAYOUTS["vggt_like"]
        # DINO features exactly representable in the kernel's dtype, so the selection cannot differ.
        feats = torch.nn.functional.normalize(torch.randn(1, layout.num_frames, layout.num_patches, 40,
                                                          generator=torch.Generator().manual_seed(2)), dim=-1)
        feats = feats.to(dtype).float()
        cases.append((f"dino_source_dino-{tag}",
                      lambda dtype=dtype, feats=feats: _dino_case(DinoTopK(topk=4), layout, dtype, features=feats),
                      "2x"))
        if dtype == torch.float32:  # the dispatch reaches the schedule (its kernel cases cover both dtypes)
            cases.append((f"dino_shared_keys_schedule-{tag}", lambda dtype=dtype: _with_env(
                "SAF3R_DINO_SCHEDULE", "shared_keys", _dino_case, DinoTopK(topk=4, source="qk"),
                LAYOUTS["vggt_like"], dtype), "2x"))
        big = TokenLayout(num_frames=2, grid=(10, 12), special_before=1)  # several query tiles per frame
        if dtype == torch.float32:  # 8x8 tiles through the dispatch: one full tile and one of 56 per frame
            cases.append((f"dino_shared_keys_64_schedule-{tag}", lambda dtype=dtype: _with_env(
                "SAF3R_DINO_SCHEDULE", "shared_keys_64", _dino_case, DinoTopK(topk=4, source="qk"), big, dtype,
                1), "2x"))
        # Block mode on 8x8 tiles (one full tile and one of 56 per frame), extra keys and none: the union schedule
        # (layer_bench's dino-block64-union row forces it) and the lists kernel, which 64 runs by default. The
        # union schedule takes 30 s a case under the interpreter (the lists kernel 1 s): extra keys in fp32, none
        # in fp16 (the block-16 specs above run it in both dtypes with extra keys).
        for keep_special in (True, False):
            spec = DinoTopK(topk=4, mode="block", block=64, source="qk", keep_special=keep_special)
            if keep_special == (dtype == torch.float32):
                cases.append((f"dino_block64_union{'-special' * keep_special}-{tag}",
                              lambda dtype=dtype, spec=spec: _with_env("SAF3R_DINO_BLOCK_KERNEL", "union", _dino_case,
                                                                       spec, big, dtype, 1),
                              "2x"))
            cases.append((f"dino_block64_lists{'-special' * keep_special}-{tag}",
                          lambda dtype=dtype, spec=spec: _with_env("SAF3R_DINO_BLOCK_KERNEL", "lists", _dino_case, spec,
                                                                   big, dtype, 1),
                          "2x"))
        cases.append((f"dino_several_tiles-{tag}",
                      lambda dtype=dtype: _dino_case(DinoTopK(topk=3, source="qk"), big, dtype, heads=1), "2x"))
        for with_extra in (False, True):
            for topk in (1, 3, 4):  # keys per query a multiple of the step (8), and not
                name = f"query_attention-k{topk}{'-extra' if with_extra else ''}-{tag}"
                cases.append((name, lambda dtype=dtype, topk=topk, with_extra=with_extra: _query_attention_case(
                    LAYOUTS["vggt_like"], dtype, topk, with_extra), "2x"))
        # The deduplicated schedule (slow under the interpreter: its sorts, 45 s a case with two heads, so one
        # here; the head stride is the block-diagonal cases'): shared and unshared keys, K < and = its key slots,
        # with and without extra keys, in fp32; in fp16 the coherent case alone (the schedule's dtype handling is
        # the block-diagonal one's, which every case above runs in both).
        shared_cases = ((3, True, False), (4, False, True)) if dtype == torch.float32 else ((4, False, True),)
        for topk, with_extra, coherent in shared_cases:
            name = f"query_attention_shared-k{topk}{'-extra' if with_extra else ''}{'-coherent' * coherent}-{tag}"
            cases.append((name, lambda dtype=dtype, topk=topk, with_extra=with_extra, coherent=coherent:
                          _query_attention_case(LAYOUTS["vggt_like"], dtype, topk, with_extra, shared_keys=True,
                                                coherent=coherent, heads=1), "2x"))
        # 64-query tiles (a padded one: the layout has 24 patches per frame), unshared keys and extra keys.
        if dtype == torch.float32:
            cases.append((f"query_attention_shared64-k3-extra-{tag}", lambda dtype=dtype: _query_attention_case(
                LAYOUTS["vggt_like"], dtype, 3, True, shared_keys=True, tile=64, heads=1), "2x"))
        if dtype == torch.float32:
            cases.append(("per_frame_topk_rows-layout", _index_rows_case, 0.0))
            cases.append(("dino_block_union_builds_no_lists", _block_union_builds_no_lists_case, 0.0))
        for channels in TOPK_CHANNELS:
            cases.append((f"per_frame_topk-c{channels}-{tag}",
                          lambda channels=channels, dtype=dtype: _topk_case(channels, dtype), 0.0))
        # ties across the kernel's 128-key chunks (the running list keeps the lower index), and its largest K
        cases.append((f"per_frame_topk-p150-{tag}", lambda dtype=dtype: _topk_case(16, dtype, p=150, topk=4), 0.0))
        cases.append((f"per_frame_topk-k16-{tag}", lambda dtype=dtype: _topk_case(40, dtype, topk=16), 0.0))
        cases.append((f"per_frame_topk-random-{tag}", lambda dtype=dtype: _topk_float_case(dtype), 1e-3))
        if dtype == torch.float32:  # fp16 cannot hold 2^-20 apart
            cases.append(("per_frame_topk-near_ties", _topk_near_tie_case, 0.0))
    return cases


@pytest.fixture(scope="module")
def interpreter_results():
    return interpreter_child.child_results(__file__)


@pytest.mark.parametrize("name", [name for name, _, _ in _interpreter_cases()])
def test_triton_kernel_under_interpreter(interpreter_results, name):
    interpreter_child.check(interpreter_results, name)


if __name__ == "__main__":
    interpreter_child.run_cases(_interpreter_cases())
