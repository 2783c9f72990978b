"""The fused q/k preparation (``SAF3R_QK_PREP=fused``): :func:`saf3r_kernels.triton_qk.norm_rope` against
upstream's own LayerNorm and 2D RoPE run in float64, with flash-attention's 2× rule (error at most twice that of
upstream's fp32 math cast to the same dtype, + 1e-6), over a grid of shapes, norms and positions; then every
registered adapter whose attention it applies to, patched with an all-dense profile, fused against upstream's prep.

The kernel runs under the Triton interpreter in child processes (``TRITON_INTERPRET=1`` must be set before Triton
is imported), through ``interpreter_child.py`` as ``test_fast_kernels.py`` does.
"""
from __future__ import annotations

import contextlib
import copy
import json
import os
import subprocess
import sys
import warnings
from pathlib import Path

import pytest
import torch
from torch import nn

import interpreter_child
from saf3r_adapters.core.registry import get_registry

FUSED_ADAPTERS = ("vggt", "pi3", "da3")
"""Adapters whose global attention is DINOv2-style with LayerNorm q/k norms and an upstream 2D RoPE."""


def _upstream_rope():
    from depth_anything_3.model.dinov2.layers.rope import RotaryPositionEmbedding2D  # on PyPI: always there

    return RotaryPositionEmbedding2D(frequency=100.0)


class _RoundedRope:
    """Upstream's RoPE in float64 on the tables it builds in ``dtype`` (π³ builds them in bf16)."""

    def __init__(self, rope, dtype):
        self.rope, self.dtype = rope, dtype

    def __call__(self, tokens, pos):
        cos, sin = self.rope._compute_frequency_components(tokens.shape[-1] // 2, int(pos.max()) + 1, tokens.device,
                                                           self.dtype)
        tables = {(tokens.shape[-1] // 2, int(pos.max()) + 1, tokens.device, tokens.dtype): (cos.double(),
                                                                                          sin.double())}
        saved, self.rope.frequency_cache = self.rope.frequency_cache, tables
        try:
            return self.rope(tokens, pos)
        finally:
            self.rope.frequency_cache = saved


def _upstream_prep(x, norm, rope, pos):
    y = norm(x) if norm is not None else x
    return rope(y, pos) if rope is not None else y


def _kernel_case(dtype, heads=3, tokens=37, head_dim=64, batch=2, with_norm=True, affine=True, with_rope=True,
                 shared_pos=False, table_dtype=torch.float32, seed=0):
    """(error, baseline error) of norm_rope on a strided q view of a qkv projection's output."""
    from saf3r_kernels import oracle, triton_qk

    gen = torch.Generator().manual_seed(seed)
    qkv = torch.randn(batch, tokens, 3, heads, head_dim, generator=gen).mul(3).add(0.5).to(dtype)
    x = qkv.permute(2, 0, 3, 1, 4)[0]  # [B, H, N, D], strided, as the attention forward's q
    norm = nn.LayerNorm(head_dim, elementwise_affine=affine) if with_norm else None
    if norm is not None and affine:
        with torch.no_grad():
            norm.weight.copy_(torch.randn(head_dim, generator=gen))
            norm.bias.copy_(torch.randn(head_dim, generator=gen))
    rope = _upstream_rope() if with_rope else None
    pos = torch.randint(0, 40, (1 if shared_pos else batch, tokens, 2), generator=gen)
    norm64 = copy.deepcopy(norm).double() if norm is not None else None  # Module.double() converts in place
    with torch.no_grad():
        if table_dtype == torch.float32:
            exact = _upstream_prep(x.double(), norm64, rope, pos)
            baseline = _upstream_prep(x.float(), norm, rope, pos).to(dtype)
        else:  # π³: q/k cast to bf16 after the norm, so upstream builds its tables and runs its RoPE in bf16
            exact = _upstream_prep(x.double(), norm64, _RoundedRope(rope, table_dtype), pos)
            baseline = _upstream_prep(_upstream_prep(x.float(), norm, None, pos).to(table_dtype), None, rope,
                                      pos).to(dtype)
        rope_args = None
        if rope is not None:
            cos, sin = rope._compute_frequency_components(head_dim // 2, int(pos.max()) + 1, x.device,
                                                          table_dtype)
            rope_args = (cos, sin, pos)
        norm_args = (norm.weight, norm.bias, norm.eps) if norm is not None else None
        out = triton_qk.norm_rope(x, dtype, norm_args, rope_args)
    if out.dtype != dtype or not out.is_contiguous():
        raise AssertionError(f"norm_rope returned {out.dtype}, contiguous={out.is_contiguous()}")
    return oracle.relative_error(out, exact), oracle.relative_error(baseline, exact)


def _adapter_case(name, autocast=False):
    """A tiny model patched with an all-dense profile, upstream's prep against fused. fp32: the relative change of
    fused's outputs against upstream's. bf16 autocast (CPU's): ``(change, baseline change)`` of fused's and of
    upstream's outputs against the fp32 forward, for the 2× rule (CPU autocast keeps layer_norm in bf16, so upstream
    runs its RoPE in bf16 here, as it does for π³ on CUDA)."""
    import saf3r_adapters as saf3r
    from saf3r_adapters.testing import flatten_outputs, relative_change
    from saf3r_kernels import triton_qk

    adapter = get_registry().adapter(name)
    torch.manual_seed(0)
    model = adapter.tiny().eval()
    args, kwargs = adapter.example_inputs(model, 2, adapter.tiny_image_hw)
    with torch.no_grad():
        fp32 = flatten_outputs(model(*args, **kwargs))
    outputs, calls = {}, []
    norm_rope = triton_qk.norm_rope

    def counting(*a, **k):
        calls.append(1)
        return norm_rope(*a, **k)

    triton_qk.norm_rope = counting
    try:
        for mode in ("upstream", "fused"):
            os.environ["SAF3R_QK_PREP"] = mode
            context = torch.autocast("cpu", dtype=torch.bfloat16) if autocast else contextlib.nullcontext()
            with saf3r.patch(model, "dense", adapter=adapter) as handle, torch.no_grad(), context:
                outputs[mode] = flatten_outputs(model(*args, **kwargs))
                if mode == "upstream" and calls:
                    raise AssertionError(f"{name}: SAF3R_QK_PREP=upstream ran the fused kernel")
                sites = [*handle.sites, *handle.frame_sites]
    finally:
        triton_qk.norm_rope = norm_rope
        os.environ.pop("SAF3R_QK_PREP", None)
    # q and k of every global and every frame-local attention module, once each
    if len(calls) != 2 * len(sites) or not handle.frame_sites:
        raise AssertionError(f"{name}: SAF3R_QK_PREP=fused ran the fused kernel {len(calls)} times for "
                             f"{len(handle.sites)} global and {len(handle.frame_sites)} frame-local modules")
    if not autocast:
        return max(relative_change(outputs["fused"], outputs["upstream"]).values())
    return (max(relative_change(outputs["fused"], fp32).values()),
            max(relative_change(outputs["upstream"], fp32).values()))


def _interpreter_cases():
    cases = []
    for dtype in (torch.float32, torch.float16):
        tag = str(dtype).removeprefix("torch.")
        for tokens, heads, head_dim in ((37, 3, 64), (130, 2, 64), (5, 1, 32), (64, 2, 128)):
            cases.append((f"norm_rope-n{tokens}-h{heads}-d{head_dim}-{tag}",
                          lambda dtype=dtype, n=tokens, h=heads, d=head_dim: _kernel_case(dtype, h, n, d), "2x"))
        for variant, kwargs in (("no-affine", {"affine": False}), ("no-norm", {"with_norm": False}),
                                ("no-rope", {"with_rope": False}), ("shared-pos", {"shared_pos": True}),
                                ("bf16-tables", {"table_dtype": torch.bfloat16})):
            cases.append((f"norm_rope-{variant}-{tag}", lambda dtype=dtype, kw=kwargs: _kernel_case(dtype, **kw),
                          "2x"))
    for name in FUSED_ADAPTERS:
        if name in get_registry().adapters and not get_registry().adapter(name).missing_upstream():
            cases.append((f"adapter-{name}-dense-fused", lambda name=name: _adapter_case(name), 1e-5))
            if name != "pi3":  # π³'s camera head takes a determinant, which CPU autocast cannot do in bf16
                cases.append((f"adapter-{name}-dense-fused-bf16-autocast",
                              lambda name=name: _adapter_case(name, autocast=True), "2x"))
    return cases


@pytest.fixture(scope="module")
def interpreter_results():
    return interpreter_child.child_results(__file__)


@pytest.mark.parametrize("name", [name for name, _, _ in _interpreter_cases()])
def test_fused_qk_prep_under_interpreter(interpreter_results, name):
    interpreter_child.check(interpreter_results, name)


def test_fused_prep_applies_to_layer_norm_and_upstream_rope_only():
    """The fused path is taken only where it reproduces the module: LayerNorm over the head (or Identity) q/k norms
    and one of the upstream 2D RoPE classes; anything else keeps upstream's ops."""
    pytest.importorskip("triton")
    from saf3r_adapters.kit.attention import fused_qk_prep

    def attention(norm=nn.LayerNorm, rope=None, dim=128, heads=2):
        attn = nn.Module()
        attn.qkv, attn.num_heads = nn.Linear(dim, 3 * dim), heads
        attn.q_norm, attn.k_norm = norm(dim // heads), norm(dim // heads)
        attn.rope = rope
        return attn

    class RMSNorm(nn.Module):
        def __init__(self, dim):
            super().__init__()

    class OtherRope(nn.Module):
        pass

    assert fused_qk_prep(attention()) is not None
    assert fused_qk_prep(attention(norm=lambda d: nn.Identity(), rope=_upstream_rope())) is not None
    assert fused_qk_prep(attention(rope=_upstream_rope())) is not None
    assert fused_qk_prep(attention(norm=RMSNorm)) is None
    assert fused_qk_prep(attention(rope=OtherRope())) is None
    assert fused_qk_prep(attention(dim=96, heads=4)) is None  # head dim 24: a quarter of 6 is no power of two


@pytest.mark.parametrize("model_name", ["vggt", "pi3", "da3-giant"])
def test_fused_prep_applies_to_every_global_layer_of_the_full_size_models(model_name):
    """The full-size architectures (built on the meta device, no weights) take the fused path in every global
    and frame-local attention layer: it must not fall back silently on the models the benchmarks time."""
    pytest.importorskip("triton")
    from saf3r_adapters.kit.attention import fused_qk_prep

    adapter = get_registry().adapter_for_model_name(model_name)
    missing = adapter.missing_upstream()
    if missing:
        pytest.skip(f"{model_name}: upstream {', '.join(missing)} not installed")
    model = adapter.build(model_name, "random", device="meta")
    sites = adapter.global_sites(model)
    assert sites and all(fused_qk_prep(site.module) is not None for site in sites)
    # and every frame-local block between them (VGGT 24, π³ 18, DA3-Giant 13: its blocks from alt_start, even)
    frame_blocks = adapter.timing_regions(model)["frame_blocks"]
    assert [site.module for site in adapter.frame_sites(model)] == [block.attn for block in frame_blocks]


class _ToyAttention(nn.Module):
    """A DINOv2-style attention of 2 heads × 16 with ``norm`` as its q/k norms and DA3's upstream 2D RoPE; its
    ``forward`` is upstream's: its own norms and RoPE, then SDPA."""

    def __init__(self, norm):
        super().__init__()
        torch.manual_seed(0)
        self.qkv, self.num_heads, self.proj = nn.Linear(32, 96), 2, nn.Linear(32, 32)
        self.q_norm, self.k_norm, self.proj_drop, self.attn_drop = norm(16), norm(16), nn.Identity(), nn.Dropout(0.0)
        self.rope = _upstream_rope()
        self.eval()

    def forward(self, x, pos=None):
        from torch.nn.functional import scaled_dot_product_attention as sdpa

        b, n, c = x.shape
        q, k, v = self.qkv(x).reshape(b, n, 3, 2, 16).permute(2, 0, 3, 1, 4).unbind(0)
        q, k = self.rope(self.q_norm(q), pos), self.rope(self.k_norm(k), pos)
        return self.proj(sdpa(q, k, v).transpose(1, 2).reshape(b, n, c))


def _toy_input():
    x = torch.randn(1, 12, 32)
    pos = torch.stack(torch.meshgrid(torch.arange(3), torch.arange(4), indexing="ij"), -1).reshape(1, 12, 2)
    return x, pos


def test_default_prep_is_fused_and_falls_back_silently_on_cpu_tensors(monkeypatch):
    """With ``$SAF3R_QK_PREP`` unset the mode is ``fused``; on CPU tensors, also under Triton's interpreter (which
    runs the kernel only where the variable names it), upstream's ops run, bitwise, the kernel is never called and
    nothing warns."""
    from torch.nn.functional import scaled_dot_product_attention as sdpa

    from saf3r_adapters.kit import attention as kit_attention

    monkeypatch.delenv("SAF3R_QK_PREP", raising=False)
    monkeypatch.setattr(kit_attention, "_WARNED", set())
    monkeypatch.setattr(kit_attention, "fused_qk_prep", lambda *a, **k: pytest.fail("the fused kernel was looked up"))
    assert kit_attention.qk_prep() == "fused"
    attn = _ToyAttention(nn.LayerNorm)
    x, pos = _toy_input()
    frame_forward = kit_attention.prep_switched_forward(attn, lambda *a, **k: pytest.fail("fused frame forward"))
    for interpreter in ("0", "1"):
        monkeypatch.setenv("TRITON_INTERPRET", interpreter)
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            out = kit_attention.dinov2_attention_forward(attn, sdpa)(x, pos)
            assert not kit_attention.fused_prep_wanted(x)
            torch.testing.assert_close(frame_forward(x, pos=pos), out, rtol=0, atol=0)
        torch.testing.assert_close(out, attn(x, pos), rtol=0, atol=0)


def test_fused_prep_that_cannot_run_warns_once_and_runs_upstream(monkeypatch):
    """``SAF3R_QK_PREP=fused`` on CPU tensors (no interpreter), on an attention whose norms the kernel does not
    reproduce, or with a Triton that is found but does not import: upstream's ops run (bitwise the module's output)
    and one warning per reason says which."""
    from torch.nn.functional import scaled_dot_product_attention as sdpa

    from saf3r_adapters.kit import attention as kit_attention

    monkeypatch.delenv("TRITON_INTERPRET", raising=False)
    monkeypatch.setattr(kit_attention, "_WARNED", set())
    monkeypatch.setenv("SAF3R_QK_PREP", "fused")
    x, pos = _toy_input()
    attn = _ToyAttention(nn.LayerNorm)
    forward = kit_attention.dinov2_attention_forward(attn, sdpa)
    with pytest.warns(UserWarning, match=r"SAF3R_QK_PREP=fused: upstream's q/k preparation runs instead \(the "
                                         r"inputs are not on a CUDA device\)"):
        out = forward(x, pos)
    torch.testing.assert_close(out, attn(x, pos), rtol=0, atol=0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        forward(x, pos)  # once per reason

    class RMSNorm(nn.Module):  # not a LayerNorm: not what the kernel reproduces
        def __init__(self, dim):
            super().__init__()
            self.weight = nn.Parameter(torch.ones(dim))

        def forward(self, t):
            return t * torch.rsqrt(t.square().mean(-1, keepdim=True) + 1e-6) * self.weight

    pytest.importorskip("triton")
    monkeypatch.setenv("TRITON_INTERPRET", "1")  # the forward's device test passes; the kernel is never reached
    attn = _ToyAttention(RMSNorm)
    with pytest.warns(UserWarning, match="_ToyAttention's q/k norms, RoPE or head dim are not ones the kernel "
                                         "reproduces"):
        out = kit_attention.dinov2_attention_forward(attn, sdpa)(x, pos)
    torch.testing.assert_close(out, attn(x, pos), rtol=0, atol=0)

    attn = _ToyAttention(nn.LayerNorm)  # one the kernel reproduces, with a Triton that is found but does not import
    import saf3r_kernels
    monkeypatch.setitem(sys.modules, "saf3r_kernels.triton_qk", None)  # `import` of a None entry: ImportError
    monkeypatch.delattr(saf3r_kernels, "triton_qk", raising=False)  # (an earlier import left it on the package)
    with pytest.warns(UserWarning, match="Triton is installed but saf3r_kernels.triton_qk does not import"):
        out = kit_attention.dinov2_attention_forward(attn, sdpa)(x, pos)
    torch.testing.assert_close(out, attn(x, pos), rtol=0, atol=0)


@pytest.mark.parametrize("name", FUSED_ADAPTERS)
def test_patch_puts_a_forward_on_every_frame_local_attention_and_takes_it_back(name):
    """A patch overrides the forward of each frame-local attention module (``frame_sites``), which on CPU tensors
    with the default preparation is the module's own: outputs bitwise the unpatched model's under an all-dense
    profile; removing the patch leaves no instance forward."""
    pytest.importorskip("triton")
    import saf3r_adapters as saf3r
    from saf3r_adapters.testing import flatten_outputs

    adapter = get_registry().adapter(name)
    if adapter.missing_upstream():
        pytest.skip(f"{name}: upstream {', '.join(adapter.missing_upstream())} not installed")
    torch.manual_seed(0)
    model = adapter.tiny().eval()
    args, kwargs = adapter.example_inputs(model, 2, adapter.tiny_image_hw)
    frame_attention = [block.attn for block in adapter.timing_regions(model)["frame_blocks"]]
    with torch.no_grad():
        expected = flatten_outputs(model(*args, **kwargs))
        with saf3r.patch(model, "dense", adapter=adapter) as handle:
            assert [site.module for site in handle.frame_sites] == frame_attention
            assert all("forward" in module.__dict__ for module in frame_attention)
            got = flatten_outputs(model(*args, **kwargs))
    assert not any("forward" in module.__dict__ for module in model.modules())
    assert got.keys() == expected.keys()
    for key in expected:
        assert torch.equal(got[key], expected[key]), key


def test_unknown_qk_prep_mode_is_one_clear_error_at_patch_time(monkeypatch, toy_registry, toy_model):
    import saf3r_adapters as saf3r
    from saf3r_adapters import Saf3rError
    from saf3r_adapters.kit.attention import qk_prep

    monkeypatch.setenv("SAF3R_QK_PREP", "fast")
    with pytest.raises(Saf3rError, match="SAF3R_QK_PREP='fast': expected one of fused, upstream"):
        qk_prep()
    with pytest.raises(Saf3rError, match="SAF3R_QK_PREP='fast'"):
        saf3r.patch(toy_model, "dense")
    assert not any("forward" in m.__dict__ for m in toy_model.modules())  # nothing left patched
    monkeypatch.delenv("SAF3R_QK_PREP")
    assert qk_prep() == "fused"


def test_qk_prep_bench_runs_on_a_tiny_layer(tmp_path):
    """``benchmarks/qk_prep_bench.py`` in its CPU smoke-test mode: every field of a run, the fused layer's output
    as close to upstream's as its prep is."""
    pytest.importorskip("triton")
    out = tmp_path / "qk_prep.json"
    repo = Path(__file__).resolve().parents[1]
    done = subprocess.run([sys.executable, str(repo / "benchmarks" / "qk_prep_bench.py"), "--out", str(out),
                           "--frames", "2", "--device", "cpu", "--tiny"], capture_output=True, text=True, timeout=300,
                          env={**os.environ, "TRITON_INTERPRET": "1", "PYTHONPATH": str(repo)})
    assert done.returncode == 0, done.stderr[-3000:]
    runs = json.loads(out.read_text())["runs"]
    assert [run["layer"] for run in runs] == ["global", "frame"]
    for run in runs:
        assert run["tokens"] == 2 * (5 + 3 * 4)
        for key in ("prep_upstream_s", "prep_fused_s", "layer_module_s", "layer_patched_upstream_s",
                    "layer_patched_fused_s"):
            assert run[key] > 0, key
        assert run["layer_patched_upstream_rel_err"] == 0.0  # the patched forward with upstream's prep is upstream's
        assert max(run["prep_rel_err_q"], run["prep_rel_err_k"], run["layer_patched_fused_rel_err"]) < 1e-5


if __name__ == "__main__":
    interpreter_child.run_cases(_interpreter_cases())


def test_position_counts_read_each_positions_tensor_once(monkeypatch):
    """Views of one positions tensor (what a forward's layers hand over) are read from the device once; another
    tensor, another view geometry, or an in-place change (where torch tracks versions) is read again."""
    from saf3r_adapters.kit import attention

    reads = []
    monkeypatch.setattr(attention, "read_position_count", lambda pos: reads.append(1) or int(pos.max()) + 1)
    counts = attention.PositionCounts()
    with torch.inference_mode():
        pos = torch.randint(0, 37, (1, 6 * 10, 2))
        for _ in range(3):  # as the layers of one forward: a new view each time
            assert counts(pos.view(6, 10, 2)) == int(pos.max()) + 1
            assert counts(pos.view(1, 60, 2)) == int(pos.max()) + 1
        assert len(reads) == 2
        assert counts(pos.clone()) == int(pos.max()) + 1 and len(reads) == 3
    grid = torch.arange(12).view(3, 4)
    assert counts(grid.view(12)) == 12 and len(reads) == 4
    assert counts(grid[:1]) == 4 and len(reads) == 5
    grid[2, 3] = 40
    assert counts(grid.view(12)) == 41 and len(reads) == 6


def test_patched_forward_opens_position_counts_for_its_input_only(toy_registry, toy_model):
    """A patch answers ``position_count`` from one :class:`PositionCounts` per input during its forward, and
    nothing is remembered outside it (removed, or between forwards)."""
    import saf3r_adapters as saf3r
    from saf3r_adapters.kit import attention

    seen = []
    adapter = toy_registry.resolve(toy_model)
    args, kwargs = adapter.example_inputs(toy_model, 2, adapter.tiny_image_hw)
    layer = adapter.global_sites(toy_model)[0].module
    layer.register_forward_pre_hook(lambda module, inputs: seen.append(attention._POSITION_COUNTS.get()))
    with torch.no_grad(), saf3r.patch(toy_model, "dense"):
        toy_model(*args, **kwargs)
        assert attention._POSITION_COUNTS.get() is None
        toy_model(*args, **kwargs)
    assert len(seen) == 2 and all(isinstance(c, attention.PositionCounts) for c in seen) and seen[0] is not seen[1]
    assert attention._POSITION_COUNTS.get() is None
