"""8-bit attention on the kept keys (``SAF3R_SPARSE_SDPA=8bit``, :mod:`saf3r_kernels.triton_8bit`) against the
float64 oracle, with flash-attention's 2× rule taken against the baseline of the same precision: the kernel's algorithm
run in float64 on the same int8 and e4m3 values (:func:`_emulated`). 8 bits round q, k, v and the probabilities far
more than bf16 does, so bf16's error is no baseline for it; the emulation holds the kernel to what its quantization
allows, a bound on the emulation's own error (:data:`ERROR_BOUND`) holds the scheme to what 8-bit attention
reaches, and the kernel must stay within a quarter of that error of the emulation.

The kernels run under the Triton interpreter in child processes (``interpreter_child.py``).
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import torch
import torch.nn.functional as F

import interpreter_child
from saf3r_kernels import oracle

REPO = Path(__file__).resolve().parents[1]

ERROR_BOUND = 0.06
"""Relative error (‖·‖₂) the emulated 8-bit attention keeps against float64 on these unit-normal inputs: about 0.04
on the CPU, from int8 q·k (1 %) and e4m3 p and v (3 % each: 3 mantissa bits)."""


def _inputs(batch, heads, queries, keys, dim, dtype, seed=0, key_stride=1, frames=False):
    """q ``[B, H, M, D]``; k, v ``[B, H, L, D]`` as strided views when ``key_stride`` > 1 (a stride head's kept
    keys), or as one frame per batch row of a ``[B, M, H, D]`` projection when ``frames`` (own-frame attention's
    non-contiguous views). k has a mean offset, which the kernel's smoothing removes."""
    gen = torch.Generator().manual_seed(seed)
    q = torch.randn(batch, heads, queries, dim, generator=gen)
    k = torch.randn(batch, heads, keys * key_stride, dim, generator=gen) + 0.5
    v = torch.randn(batch, heads, keys * key_stride, dim, generator=gen)
    if frames:
        q, k, v = (x.transpose(1, 2).contiguous().transpose(1, 2) for x in (q, k, v))
    q, k, v = q.to(dtype), k.to(dtype), v.to(dtype)
    return q, k[:, :, ::key_stride], v[:, :, ::key_stride]


def _emulated(q, k, v):
    """The kernel's algorithm in float64 on the int8 and e4m3 values it computes with: blocks of 128 queries over
    blocks of 64 keys, online softmax from the running maximum, probabilities times 448 rounded by torch's e4m3
    cast."""
    from saf3r_kernels import triton_8bit

    *batch, m, dim = q.shape
    length = k.shape[-2]
    q8, q_scale = triton_8bit.quantize(q, triton_8bit.QUERY_BLOCK, int8=True,
                                       extra_scale=dim ** -0.5 * triton_8bit.LOG2E)
    k8, k_scale = triton_8bit.quantize(k, triton_8bit.KEY_BLOCK, int8=True, smooth=True)
    v8, v_scale = triton_8bit.quantize(v, triton_8bit.KEY_BLOCK, per_channel=True, transpose=True)
    qd = (q8.double() * q_scale.double().repeat_interleave(triton_8bit.QUERY_BLOCK, 1)[..., None])[:, :m]
    kd = k8.double() * k_scale.double().repeat_interleave(triton_8bit.KEY_BLOCK, 1)[..., None]
    vd = v8.double().transpose(1, 2)
    m_i = torch.full(qd.shape[:2], float("-inf"), dtype=torch.float64)
    l_i = torch.zeros_like(m_i)
    acc = torch.zeros_like(qd)
    for start in range(0, kd.shape[1], triton_8bit.KEY_BLOCK):
        cols = slice(start, start + triton_8bit.KEY_BLOCK)
        s = qd @ kd[:, cols].transpose(1, 2)
        s[:, :, max(0, length - start):] = float("-inf")
        m_new = torch.maximum(m_i, s.amax(-1))
        alpha, p = torch.exp2(m_i - m_new), torch.exp2(s - m_new[..., None])
        l_i = l_i * alpha + p.sum(-1)
        p8 = (p * 448).float().to(torch.float8_e4m3fn).double()
        acc = acc * alpha[..., None] + p8 @ vd[:, cols]
        m_i = m_new
    out = acc * (v_scale.double() / 448)[:, None, :] / l_i[..., None]
    return out.view(*batch, m, dim)


def _exact(q, k, v):
    return F.scaled_dot_product_attention(q.double(), k.double(), v.double())


def _attention_case(batch, heads, queries, keys, dim, dtype, **layout):
    """``(kernel's error, emulation's error)`` against float64, for the 2× rule; also fails if the emulation's own
    error exceeds :data:`ERROR_BOUND`, or the output's shape, dtype or layout is not SDPA's."""
    from saf3r_kernels import triton_8bit

    q, k, v = _inputs(batch, heads, queries, keys, dim, dtype, **layout)
    out = triton_8bit.attention(q, k, v)
    if out.shape != q.shape or out.dtype != q.dtype or not out.is_contiguous():
        raise AssertionError(f"output {tuple(out.shape)} {out.dtype}, contiguous {out.is_contiguous()}")
    exact, emulation = _exact(q, k, v), _emulated(q, k, v)
    emulated = oracle.relative_error(emulation, exact)
    if emulated > ERROR_BOUND:
        raise AssertionError(f"emulated 8-bit error {emulated:.3g} > {ERROR_BOUND}")
    # The kernel is the emulated algorithm: it differs from it by the fp32 rounding of scores and probabilities
    # (which now and then moves a probability across an e4m3 rounding boundary), far less than 8 bits' own error.
    apart = (out.double() - emulation).norm().item() / exact.norm().item()
    if apart > 0.25 * emulated + 1e-6:
        raise AssertionError(f"kernel differs from the emulation by {apart:.3g}, 8 bits' error is {emulated:.3g}")
    return oracle.relative_error(out, exact), emulated


def _key_block_case(block):
    """The attention case with ``block`` keys per block (the benchmark's ``--key-blocks``), kernel and emulation
    alike."""
    from saf3r_kernels import triton_8bit

    shipped, triton_8bit.KEY_BLOCK = triton_8bit.KEY_BLOCK, block
    try:
        return _attention_case(1, 2, 150, 300, 64, torch.float32)
    finally:
        triton_8bit.KEY_BLOCK = shipped


def _quantize_case(rows, int8=False, smooth=False, per_channel=False, transpose=False):
    """Largest dequantization error of :func:`triton_8bit.quantize` in units of the rounding it allows (half a step:
    of int8 at the block's scale, of e4m3's 3 mantissa bits at the element's own), so at most 1; pad rows zero and the
    scales as defined."""
    from saf3r_kernels import triton_8bit

    gen = torch.Generator().manual_seed(1)
    x = (torch.randn(2, 3, 200, 32, generator=gen) * torch.logspace(-3, 2, 32)).transpose(1, 2).transpose(1, 2)
    x = x + 0.3 if smooth else x
    x8, scales = triton_8bit.quantize(x, rows, int8=int8, smooth=smooth, per_channel=per_channel,
                                      transpose=transpose)
    if x8.dtype != (torch.int8 if int8 else torch.float8_e4m3fn):
        raise AssertionError(f"quantized dtype {x8.dtype}")
    values = x8.float().transpose(1, 2) if transpose else x8.float()  # [n, Lp, D]
    if values.shape != (6, triton_8bit.triton.cdiv(200, rows) * rows, 32):
        raise AssertionError(f"quantized shape {tuple(x8.shape)}")
    if values[:, 200:].abs().max() > 0:
        raise AssertionError("pad rows are not zero")
    source = x.reshape(6, 200, 32)
    if smooth:
        source = source - source.mean(1, keepdim=True)
    top = 127 if int8 else 448
    if per_channel:
        step_scale = scales[:, None, :]  # [n, 1, D]
        expected = source.abs().amax(1) / top
    else:
        step_scale = scales.repeat_interleave(rows, 1)[:, :200, None]  # [n, L, 1]
        expected = torch.stack([source[:, i:i + rows].abs().amax((1, 2)) for i in range(0, 200, rows)], 1) / top
    if not torch.allclose(scales, expected, rtol=1e-6, atol=0):
        raise AssertionError(f"scales are not the blocks' (or channels') max over {top}")
    scaled = source / step_scale
    if int8:
        half_step = torch.full_like(scaled, 0.5)
    else:  # e4m3's half step at |x|: 2^(floor(log2|x|) - 4), at least the subnormal half step 2^-10
        half_step = torch.exp2(torch.floor(torch.log2(scaled.abs().clamp_min(2 ** -6))) - 4)
    return ((values[:, :200] - scaled).abs() / half_step).max().item()


def _cast_case():
    """Mismatches between the kernels' float → e4m3 rounding and torch's cast, as float values (±0 equal), over
    normal, subnormal and saturating inputs."""
    import triton
    import triton.language as tl
    from saf3r_kernels import triton_8bit

    globals()["triton_8bit"] = triton_8bit  # the interpreter runs a kernel with its module's globals, not closures

    @triton.jit
    def cast(x_ptr, y_ptr, N: tl.constexpr):
        offs = tl.arange(0, N)
        tl.store(y_ptr + offs, triton_8bit._to_e4m3(tl.load(x_ptr + offs), True))

    gen = torch.Generator().manual_seed(2)
    x = torch.cat([(torch.rand(12000, generator=gen) * 2 - 1) * 470, (torch.rand(3000, generator=gen) * 2 - 1) / 30,
                   (torch.rand(1000, generator=gen) * 2 - 1) / 500, torch.tensor([448.0, -448.0, 500.0, 2 ** -10])])
    x = F.pad(x, (0, 16384 - x.numel()))
    y = torch.empty(16384, dtype=torch.float8_e4m3fn)
    cast[(1,)](x, y, 16384)
    return float((y.float() != x.clamp(-448, 448).to(torch.float8_e4m3fn).float()).sum())


def _score_conversion_case():
    """Mismatched bits between :func:`triton_8bit._int_to_float` (the magic add and the conversion instruction alike)
    and torch's int32 → fp32 over the range of int8 q·kᵀ at head dim 256 (±256 · 127²), ends included."""
    import triton
    import triton.language as tl
    from saf3r_kernels import triton_8bit

    globals()["triton_8bit"] = triton_8bit  # the interpreter runs a kernel with its module's globals, not closures

    @triton.jit
    def convert(x_ptr, y_ptr, N: tl.constexpr, MAGIC: tl.constexpr):
        offs = tl.arange(0, N)
        tl.store(y_ptr + offs, triton_8bit._int_to_float(tl.load(x_ptr + offs), MAGIC))

    bound = 256 * 127 ** 2
    gen = torch.Generator().manual_seed(3)
    x = torch.cat([torch.randint(-bound, bound + 1, (8186,), generator=gen, dtype=torch.int32),
                   torch.tensor([-bound, bound, 0, -1, 1, 2 ** 21], dtype=torch.int32)])
    mismatches = 0
    for magic in (True, False):
        y = torch.empty(8192, dtype=torch.float32)
        convert[(1,)](x, y, 8192, magic)
        mismatches += int((y.view(torch.int32) != x.float().view(torch.int32)).sum())
    return float(mismatches)


def _conversion_choice_case():
    """Largest difference between the attention's outputs with ``SCORE_CONVERSION`` ``magic`` and ``cvt`` (the
    benchmark times both): the same scores, so the same outputs."""
    from saf3r_kernels import triton_8bit

    q, k, v = _inputs(1, 2, 150, 300, 64, torch.float32)
    outputs = {}
    for choice in triton_8bit.SCORE_CONVERSIONS:
        shipped, triton_8bit.SCORE_CONVERSION = triton_8bit.SCORE_CONVERSION, choice
        try:
            outputs[choice] = triton_8bit.attention(q, k, v)
        finally:
            triton_8bit.SCORE_CONVERSION = shipped
    return float((outputs["magic"] - outputs["cvt"]).abs().max())


def _attend_case(dim):
    """``fast.shared_keys`` on a stride head's kept keys under ``SAF3R_SPARSE_SDPA=8bit``: the 2× rule against the
    emulation, so the choice reaches the kernel."""
    import os

    from saf3r_kernels import KernelContext, Stride, TokenLayout, fast

    layout = TokenLayout(num_frames=3, grid=(6, 8), special_before=2)
    q, k, v = _inputs(1, 2, layout.num_tokens, layout.num_tokens, dim, torch.float32)
    spec = Stride(stride=3, keep_special=False, keep_anchor=False)
    os.environ["SAF3R_SPARSE_SDPA"] = "8bit"
    try:
        out = fast.shared_keys(spec, q, k, v, KernelContext(layout))
    finally:
        del os.environ["SAF3R_SPARSE_SDPA"]
    kept = slice(spec.offset, None, spec.stride)
    exact = _exact(q, k[:, :, kept], v[:, :, kept])
    emulated = _emulated(q, k[:, :, kept], v[:, :, kept])
    return oracle.relative_error(out, exact), oracle.relative_error(emulated, exact)


def _adapter_case(name="da3"):
    """A tiny model (DA3's: head dim 64) patched with a stride-2 profile, under ``SAF3R_SPARSE_SDPA=8bit`` against
    ``default``: the largest relative change of an output; fails unless the 8-bit kernel ran in every patched layer."""
    import os

    import saf3r_adapters as saf3r
    from saf3r_adapters.core.registry import get_registry
    from saf3r_adapters.testing import flatten_outputs, relative_change
    from saf3r_kernels import triton_8bit

    adapter = get_registry().adapter(name)
    torch.manual_seed(0)
    model = adapter.tiny().eval()
    args, kwargs = adapter.example_inputs(model, 3, adapter.tiny_image_hw)
    calls, real = [], triton_8bit.attention

    def counting(*a):
        calls.append(1)
        return real(*a)

    outputs = {}
    triton_8bit.attention = counting
    try:
        for mode in ("default", "8bit"):
            os.environ["SAF3R_SPARSE_SDPA"] = mode
            profile = saf3r.uniform_profile(model, "stride", adapter=adapter, stride=2)
            with saf3r.patch(model, profile, adapter=adapter) as handle, torch.no_grad():
                outputs[mode] = flatten_outputs(model(*args, **kwargs))
    finally:
        triton_8bit.attention = real
        os.environ.pop("SAF3R_SPARSE_SDPA", None)
    if len(calls) < len(handle.sites):
        raise AssertionError(f"the 8-bit kernel ran {len(calls)} times for {len(handle.sites)} patched layers")
    return max(relative_change(outputs["8bit"], outputs["default"]).values())


def _autocast_case():
    """Under autocast the output has autocast's dtype, as SDPA's (fp32 q and k from upstream's q/k preparation, bf16
    v), and the same values as the call without autocast, rounded to bf16: their relative difference."""
    from saf3r_kernels import triton_8bit

    q, k, v = _inputs(1, 2, 130, 70, 64, torch.float32)
    plain = triton_8bit.attention(q, k, v.bfloat16())
    with torch.autocast("cpu", dtype=torch.bfloat16):
        cast = triton_8bit.attention(q, k, v.bfloat16())
        sdpa = F.scaled_dot_product_attention(q, k, v.bfloat16())
    if plain.dtype != torch.float32 or cast.dtype != sdpa.dtype != torch.bfloat16:
        raise AssertionError(f"dtypes: plain {plain.dtype}, under autocast {cast.dtype}, SDPA {sdpa.dtype}")
    return oracle.relative_error(cast, plain.bfloat16().double())


def _interpreter_cases():
    cases = []
    for dtype in (torch.float32, torch.float16):
        tag = str(dtype).removeprefix("torch.")
        for batch, heads, queries, keys, dim in ((1, 2, 300, 200, 64), (2, 1, 1, 1, 64), (1, 1, 129, 65, 32),
                                                 (1, 2, 64, 130, 128)):
            cases.append((f"attention-b{batch}-h{heads}-m{queries}-l{keys}-d{dim}-{tag}",
                          lambda a=(batch, heads, queries, keys, dim, dtype): _attention_case(*a), "2x"))
        cases.append((f"attention-strided-keys-{tag}",
                      lambda dtype=dtype: _attention_case(1, 2, 150, 90, 64, dtype, key_stride=3), "2x"))
        cases.append((f"attention-frame-views-{tag}",
                      lambda dtype=dtype: _attention_case(3, 2, 70, 70, 64, dtype, frames=True), "2x"))
    cases.append(("attention-key-block128", lambda: _key_block_case(128), "2x"))
    for rows in (64, 128):
        for name, kw in (("int8-blocks", {"int8": True}), ("int8-smooth", {"int8": True, "smooth": True}),
                         ("e4m3-blocks", {}), ("e4m3-per-channel-transposed", {"per_channel": True,
                                                                               "transpose": True})):
            cases.append((f"quantize-{rows}-{name}", lambda rows=rows, kw=kw: _quantize_case(rows, **kw), 1.0))
    cases.append(("cast-rounds-as-torch", _cast_case, 0.0))
    cases.append(("score-conversion-exact", _score_conversion_case, 0.0))
    cases.append(("score-conversion-choice-same-output", _conversion_choice_case, 0.0))
    cases.append(("attend-stride-head-8bit", lambda: _attend_case(64), "2x"))
    cases.append(("adapter-da3-stride2-8bit", _adapter_case, 0.03))
    cases.append(("autocast-output-dtype", _autocast_case, 1e-6))
    return cases


@pytest.fixture(scope="module")
def interpreter_results():
    return interpreter_child.child_results(__file__)


@pytest.mark.parametrize("name", [name for name, _, _ in _interpreter_cases()])
def test_8bit_kernels_under_interpreter(interpreter_results, name):
    interpreter_child.check(interpreter_results, name)


def test_8bit_choice_falls_back_to_sdpa_where_the_kernel_does_not_run(monkeypatch):
    """On a CPU tensor without the interpreter, or a head dim the kernel does not take, ``8bit`` is torch's SDPA."""
    pytest.importorskip("triton")
    from saf3r_kernels import attend as attend_module

    monkeypatch.setenv("SAF3R_SPARSE_SDPA", "8bit")
    for dim in (64, 24):
        q, k, v = torch.randn(3, 1, 2, 9, dim).unbind(0)
        assert torch.equal(attend_module.attend(q, k, v), F.scaled_dot_product_attention(q, k, v))


def test_8bit_supports_sdpa_convention_inputs_only():
    pytest.importorskip("triton")
    from saf3r_kernels import triton_8bit

    q, k = torch.empty(1, 2, 5, 64), torch.empty(1, 2, 7, 64)
    assert triton_8bit.supports(q, k, k)
    assert not triton_8bit.supports(q[0, 0], k[0, 0], k[0, 0])  # no head dim
    assert not triton_8bit.supports(q[..., :48], k[..., :48], k[..., :48])  # 48 is no power of two
    assert not triton_8bit.supports(q, k[:, :1], k[:, :1])  # other heads
    assert not triton_8bit.supports(q, k[:, :, :0], k[:, :, :0])  # no key
    with pytest.raises(ValueError, match=r"8-bit attention: unsupported inputs q \(1, 2, 5, 48\)"):
        triton_8bit.attention(q[..., :48], k[..., :48], k[..., :48])


def test_scheme_comparison_prefers_int8_for_qk(tmp_path):
    """``benchmarks/attention_8bit_schemes.py`` on a small shape: every scheme's error, and the reason the kernel
    takes int8 for q·kᵀ (on peaked scores int8 q·kᵀ is more accurate than e4m3, alone and in the whole scheme)."""
    out = tmp_path / "schemes.json"
    done = subprocess.run([sys.executable, str(REPO / "benchmarks" / "attention_8bit_schemes.py"), "--out", str(out),
                           "--heads", "2", "--queries", "256", "--keys", "512"], capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr[-2000:]
    errors = json.loads(out.read_text())["relative_error"]
    assert set(errors) == {"flat", "peaked"}
    for row in errors.values():
        assert all(0 < value < 0.2 for value in row.values()), row
        assert row["bf16_sdpa"] < row["int8_qk+e4m3_pv"]
    peaked = errors["peaked"]
    assert peaked["int8_qk_only"] < peaked["e4m3_qk_only"] / 2
    assert peaked["int8_qk+e4m3_pv"] < peaked["e4m3_qk+e4m3_pv"]


def test_bench_runs_on_a_tiny_layout(tmp_path):
    """``benchmarks/attention_8bit_bench.py`` in its CPU smoke-test mode: a row per case with its times and both
    errors, the 8-bit error the larger; no GPU is bad input (exit 2, one line)."""
    pytest.importorskip("triton")
    out = tmp_path / "bench.json"
    script = str(REPO / "benchmarks" / "attention_8bit_bench.py")
    done = subprocess.run([sys.executable, script, "--out", str(out), "--frames", "2", "--device", "cpu", "--tiny",
                           "--repeats", "1"], capture_output=True, text=True, timeout=300,
                          env={**os.environ, "TRITON_INTERPRET": "1"})
    assert done.returncode == 0, done.stderr[-3000:]
    runs = json.loads(out.read_text())["runs"]
    assert [row["case"] for row in runs] == ["stride4", "stride8", "qprobe_every6", "anchor_frame", "own_frame"]
    for row in runs:
        assert row["sdpa_default_s"] > 0 and row["8bit_s"] > 0 and row["8bit_quantize_s"] > 0
        assert row["8bit_key_block128_s"] > 0 and "8bit_key_block64_s" not in row  # 64 is the shipped size
        assert row["8bit_cvt_s"] > 0 and "8bit_magic_s" not in row  # magic is the shipped conversion
        for label in ("flat", "peaked"):
            assert 0 < row[f"{label}_rel_err_bf16"] < row[f"{label}_rel_err_8bit"] < 0.1, row
    bad = subprocess.run([sys.executable, script, "--out", str(tmp_path / "none.json"), "--device", "cpu"],
                         capture_output=True, text=True, timeout=120,
                         env={k: v for k, v in os.environ.items() if k != "TRITON_INTERPRET"})
    assert bad.returncode == 2 and "does not run on cpu" in bad.stderr.strip().splitlines()[-1]
    assert not (tmp_path / "none.json").exists()


if __name__ == "__main__":
    interpreter_child.run_cases(_interpreter_cases())
