"""Replacement forwards for upstream attention modules: the module's own math with ``attend`` in SDPA's place."""
from __future__ import annotations

import importlib.util
import os
import warnings
from contextvars import ContextVar, Token
from typing import TYPE_CHECKING, Callable

import torch
import torch.nn.functional as F
from torch import nn

from saf3r_adapters.core.errors import Saf3rError
from saf3r_kernels import choices

if TYPE_CHECKING:  # the core's protocol; the core imports this kit for its default forward
    from saf3r_adapters.core.adapter import Attend


HEAD_CHUNK_BYTES = 256 << 20
"""Bytes of one head chunk's fp32 q (or k): bounds the q/k norm and RoPE intermediates of a patched layer."""


def heads_per_chunk(num_heads: int, tokens: int, head_dim: int, batch: int = 1) -> int:
    """Heads prepared and attended together: as many as keep one chunk's fp32 q within :data:`HEAD_CHUNK_BYTES`
    (at least 1), e.g. 1 of VGGT's 16 heads at 500 frames of 518×518, 2 at 300, 7 at 100."""
    return max(1, min(num_heads, HEAD_CHUNK_BYTES // max(1, batch * tokens * head_dim * 4)))


QK_PREPS = ("fused", "upstream")
"""How a patched DINOv2-style attention prepares q and k (``$SAF3R_QK_PREP``): ``fused`` (the default), one Triton
kernel per tensor (:func:`fused_qk_prep`) where it runs (:func:`fused_prep_wanted`, :func:`fused_prep_applies`),
the module's own ops elsewhere; ``upstream``, the module's own norms and RoPE everywhere, bitwise upstream's. The
default is fused because on an H100 it made VGGT's and DA3-Giant's saf3r forward at 500 frames 13 % and 11 % faster
and 1.2 and 7.6 GB lighter (BENCHMARKS.md, run 9)."""
ROPE2D_TABLES = {"RotaryPositionEmbedding2D": "_compute_frequency_components", "RoPE2D": "get_cos_sin"}
"""Upstream 2D RoPE classes the fused preparation reproduces, and the method of each that returns its ``(cos, sin)``
tables ``(dim, seq_len, device, dtype)``: VGGT's and DA3's, and π³'s PyTorch one (not its compiled cuRoPE2D)."""


def qk_prep() -> str:
    """``$SAF3R_QK_PREP``, else ``fused``; another value is a :class:`Saf3rError`."""
    try:
        return choices.read("SAF3R_QK_PREP", QK_PREPS)
    except ValueError as exc:
        raise Saf3rError(str(exc)) from None


def fused_prep_asked() -> bool:
    """Whether ``$SAF3R_QK_PREP`` names ``fused`` (not the default): then a forward where it cannot run warns."""
    return os.environ.get("SAF3R_QK_PREP") == "fused"


def fused_prep_wanted(x: torch.Tensor) -> bool:
    """Whether a forward on ``x`` takes the fused preparation (where the module fits, :func:`fused_prep_applies`):
    :func:`qk_prep` is ``fused`` and ``x`` is on a CUDA device, or on the CPU under Triton's interpreter where
    ``SAF3R_QK_PREP=fused`` names it (the tests; the default leaves the interpreter's CPU runs upstream's)."""
    return qk_prep() == "fused" and (x.is_cuda or (_interpreting() and fused_prep_asked()))


def fused_qk_prep(attn: nn.Module, cast_qk_to_v: bool = False) -> Callable | None:
    """``prep(pos, out_dtype, like)``, which looks up the RoPE tables once for a forward's positions (q's or k's
    tensor ``like`` gives the device and, normed, the dtype) and returns ``(q, k) -> (q, k)``: ``rope(q_norm(q))``
    and ``rope(k_norm(k))`` of ``attn`` (``[B, H, N, D]``, any chunk of heads), each as one Triton kernel
    (:func:`saf3r_kernels.triton_qk.norm_rope`), in ``out_dtype`` (the attention's, v's dtype), with upstream's own
    RoPE tables in the dtype upstream builds them. None where it does not apply: no Triton, q/k norms other than a
    LayerNorm over the head or Identity, a RoPE other than :data:`ROPE2D_TABLES`'s, a head dim other than 4 × a
    power of two.

    The same math as upstream's element-wise ops, in fp32 with one rounding at the end where upstream rounds after
    each op (under autocast upstream keeps fp32 q/k and SDPA casts them; π³ casts after the norm).
    """
    if not fused_prep_applies(attn):
        return None
    try:
        from saf3r_kernels import triton_qk
    except ImportError:  # found but not importable
        return None
    head_dim = dinov2_head_dim(attn)
    rope = getattr(attn, "rope", None)
    tables = _rope_tables(rope)

    def prep(pos: torch.Tensor | None, out_dtype: torch.dtype, like: torch.Tensor) -> Callable:
        rope_args = None
        if rope is not None and pos is not None:
            # The dtype of the tokens upstream hands its RoPE, in which it builds its tables: after π³'s cast, v's;
            # else what the norm returns under the caller's autocast (CUDA's runs layer_norm in fp32, the CPU's
            # does not), found by norming one token.
            table_dtype = out_dtype if cast_qk_to_v else attn.q_norm(like[:, :1, :1]).dtype
            cos, sin = tables(head_dim // 2, position_count(pos), like.device, table_dtype)  # upstream's own cache
            rope_args = (cos, sin, pos)

        def one(x, norm):
            norm_args = (norm.weight, norm.bias, norm.eps) if isinstance(norm, nn.LayerNorm) else None
            return triton_qk.norm_rope(x, out_dtype, norm_args, rope_args)

        return lambda q, k: (one(q, attn.q_norm), one(k, attn.k_norm))

    return prep


class PositionCounts:
    """``int(pos.max()) + 1``, the RoPE table length that covers ``pos``, for the positions tensors of one input: read
    from the device once per tensor, not in every layer. A forward's layers hand over views of the same positions;
    a view matches a remembered one on the same memory (data pointer, storage offset, shape, strides) and, where torch
    tracks it (not for inference tensors, which nothing changes in a forward), the same version. The remembered
    tensors are kept alive for the input, so no other tensor can take their memory meanwhile.

    Why: reading the max is a host-device sync. One in every attention layer kept the host from running ahead of
    the GPU, so each one-time cost of a first forward (cuDNN plans for new SDPA shapes, CUDA's lazy loading of a
    kernel) stalled the GPU instead of overlapping the work queued before it (BENCHMARKS.md, runs 29–31).
    """

    def __init__(self):
        self._seen: list[tuple[torch.Tensor, tuple, int | None, int]] = []

    def __call__(self, pos: torch.Tensor) -> int:
        where = (pos.device, pos.untyped_storage().data_ptr(), pos.storage_offset(), tuple(pos.shape), pos.stride())
        version = _version(pos)
        for _, seen_where, seen_version, count in self._seen:
            if seen_where == where and seen_version == version:
                return count
        count = read_position_count(pos)
        self._seen.append((pos, where, version, count))
        return count


_POSITION_COUNTS: ContextVar[PositionCounts | None] = ContextVar("saf3r_position_counts", default=None)


def begin_input_positions() -> Token:
    """Remember position counts (:class:`PositionCounts`) until :func:`end_input_positions`: a patch opens this for
    each input of its model, around the forward that every patched layer runs in."""
    return _POSITION_COUNTS.set(PositionCounts())


def end_input_positions(token: Token) -> None:
    """Forget the input's position counts and the tensors they keep alive."""
    try:
        _POSITION_COUNTS.reset(token)
    except ValueError:  # another context or thread opened it: just close it
        _POSITION_COUNTS.set(None)


def position_count(pos: torch.Tensor) -> int:
    """The RoPE table length for ``pos``: the open input's :class:`PositionCounts`, else read now."""
    counts = _POSITION_COUNTS.get()
    return read_position_count(pos) if counts is None else counts(pos)


def read_position_count(pos: torch.Tensor) -> int:
    """``int(pos.max()) + 1``, read from the device (a sync)."""
    return int(pos.max()) + 1


def _version(x: torch.Tensor) -> int | None:
    try:
        return x._version
    except RuntimeError:  # an inference tensor has no version counter
        return None


def fused_prep_applies(attn: nn.Module) -> bool:
    """Whether :func:`fused_qk_prep` reproduces ``attn``: Triton installed, q/k norms a LayerNorm over the head or
    Identity, no RoPE or one of :data:`ROPE2D_TABLES`'s, a head dim of 4 × a power of two. Decided without importing
    Triton (found, not loaded): a patch asks it of every frame-local module, in the default mode too."""
    return fused_prep_mismatch(attn) is None


def fused_prep_mismatch(attn: nn.Module) -> str | None:
    """Why :func:`fused_prep_applies` is False for ``attn``, in words; None where it is True."""
    if importlib.util.find_spec("triton") is None:  # Triton is optional (saf3r[fast])
        return "Triton is not installed"
    head_dim = dinov2_head_dim(attn)

    def fits(norm):
        return isinstance(norm, nn.Identity) or (isinstance(norm, nn.LayerNorm)
                                                 and tuple(norm.normalized_shape) == (head_dim,))

    rope = getattr(attn, "rope", None)
    quarter = head_dim // 4
    if (fits(attn.q_norm) and fits(attn.k_norm) and (rope is None or _rope_tables(rope) is not None)
            and head_dim % 4 == 0 and quarter & (quarter - 1) == 0):
        return None
    return f"{type(attn).__name__}'s q/k norms, RoPE or head dim are not ones the kernel reproduces"


def dinov2_head_dim(attn: nn.Module) -> int:
    """Head dim of DINOv2-style attention: its ``qkv`` Linear packs q, k and v of ``num_heads`` heads."""
    return attn.qkv.out_features // (3 * attn.num_heads)


def _rope_tables(rope: nn.Module | None) -> Callable | None:
    # The method of an upstream 2D RoPE (ROPE2D_TABLES) that returns its (cos, sin) tables; None for another RoPE.
    return getattr(rope, ROPE2D_TABLES.get(type(rope).__name__, ""), None) if rope is not None else None


def sdpa(q: torch.Tensor, k: torch.Tensor, v: torch.Tensor) -> torch.Tensor:
    """Dense attention as the frame-local modules call it in inference (no mask, no dropout)."""
    return F.scaled_dot_product_attention(q, k, v)


def prep_switched_forward(module: nn.Module, fused_forward: Callable) -> Callable:
    """``forward(x, ...)`` of a frame-local attention module: ``fused_forward`` where the fused preparation runs on
    ``x`` (:func:`fused_prep_wanted`), else the module's own class forward (bitwise upstream), chosen per call like
    the global layers' preparation."""
    own = type(module).forward.__get__(module)

    def forward(*args, **kwargs):
        x = args[0] if args else kwargs["x"]
        return (fused_forward if fused_prep_wanted(x) else own)(*args, **kwargs)

    return forward


def dinov2_attention_forward(attn: nn.Module, attend: Attend, cast_qk_to_v: bool = False,
                             pos_arg: str = "pos") -> Callable:
    """Forward for DINOv2-style attention (VGGT, DA3, π³): ``qkv`` Linear → ``[3, B, H, N, D]``, ``q_norm`` /
    ``k_norm``, optional ``rope(x, pos)``, attention, ``proj``, ``proj_drop``.

    ``cast_qk_to_v`` repeats π³'s ``.to(v.dtype)`` after the norms; ``pos_arg`` names the position argument.
    The returned function has upstream's signature ``forward(x, <pos_arg>=None, **unused)``.

    When ``attend`` takes head chunks (``attend.takes_head_chunks``, saf3r's own patch), the norms, RoPE and
    attention run a chunk of heads at a time (:func:`heads_per_chunk`): the same per-head math, without the
    whole layer's fp32 q and k and their RoPE intermediates alive at once. With ``SAF3R_QK_PREP=fused``
    (:func:`qk_prep`, the default), on CUDA tensors the norms and RoPE of q and of k run as one kernel each
    (:func:`fused_qk_prep`).
    """
    qk_prep()  # a bad $SAF3R_QK_PREP fails when the forward is built (at patch time), not inside a forward
    chunked = getattr(attend, "takes_head_chunks", False)
    fused = _UNRESOLVED  # fused_qk_prep's result, resolved at the first forward that asks for it (imports Triton)
    unfused_reason = ""  # why it is None (then), found once with it

    def forward(x, *args, **kwargs):
        nonlocal fused, unfused_reason
        pos = args[0] if args else kwargs.get(pos_arg)
        if attn.training and getattr(attn.attn_drop, "p", 0.0) > 0:
            raise RuntimeError("saf3r-patched attention is for inference; call model.eval() first")
        b, n, c = x.shape
        heads, head_dim = attn.num_heads, c // attn.num_heads
        qkv = attn.qkv(x).reshape(b, n, 3, heads, head_dim).permute(2, 0, 3, 1, 4)
        q_all, k_all, v = qkv.unbind(0)
        rope = getattr(attn, "rope", None)
        fused_prep = None
        if fused_prep_wanted(x):
            if fused is _UNRESOLVED:
                fused = fused_qk_prep(attn, cast_qk_to_v)
                if fused is None:
                    # Where the module fits, the one way left to None is a Triton found that fails to import.
                    unfused_reason = (fused_prep_mismatch(attn)
                                      or "Triton is installed but saf3r_kernels.triton_qk does not import")
            if fused is None:
                _upstream_prep_instead(unfused_reason)
            else:  # the tables once per forward, not per head chunk
                fused_prep = fused(pos, v.dtype, q_all)
        elif qk_prep() == "fused":  # not SAF3R_QK_PREP=upstream: so the inputs are what keeps the kernel out
            _upstream_prep_instead("the inputs are not on a CUDA device")

        def prepare(q, k):
            if fused_prep is not None:
                return fused_prep(q, k)
            q, k = attn.q_norm(q), attn.k_norm(k)
            if cast_qk_to_v:
                q, k = q.to(v.dtype), k.to(v.dtype)
            if rope is not None and pos is not None:
                # One at a time, as upstream does: `q, k = rope(q), rope(k)` would keep the normed q alive through
                # k's RoPE, a q-sized fp32 tensor above dense's peak (VGGT's peak is there: 0.4 GiB at 200 frames).
                q = rope(q, pos)
                k = rope(k, pos)
            return q, k

        if not chunked:
            out = attend(*prepare(q_all, k_all), v).transpose(1, 2).reshape(b, n, c)
        else:
            step = heads_per_chunk(heads, n, head_dim, b)
            out = torch.empty(b, n, heads, head_dim, dtype=v.dtype, device=v.device)
            for start in range(0, heads, step):
                chunk = slice(start, min(heads, start + step))
                q, k = prepare(q_all[:, chunk], k_all[:, chunk])
                out[:, :, chunk] = attend(q, k, v[:, chunk], heads=chunk).transpose(1, 2)
                del q, k
            out = out.reshape(b, n, c)
        return attn.proj_drop(attn.proj(out))

    return forward


_UNRESOLVED = object()  # a fused preparation not yet looked up (None means: looked up, does not apply)
_WARNED: set[str] = set()


def _upstream_prep_instead(reason: str) -> None:
    # Once per reason and process: a user who asked for the fused prep by name learns that it did not run, and why.
    # The default falls back in silence (CPU runs, a module the kernel does not reproduce, SAF3R_QK_PREP=upstream).
    if fused_prep_asked() and reason not in _WARNED:
        _WARNED.add(reason)
        warnings.warn(f"SAF3R_QK_PREP=fused: upstream's q/k preparation runs instead ({reason})", stacklevel=3)


def _interpreting() -> bool:
    # Triton's interpreter runs the fused kernel on CPU tensors (the tests).
    return os.environ.get("TRITON_INTERPRET") == "1"
