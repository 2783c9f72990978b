"""The replacement attention forwards keep no tensor alive longer than upstream's forward does (peak memory)."""
import weakref

import pytest
import torch
from torch import nn
import torch.nn.functional as F

from saf3r_adapters.kit.attention import dinov2_attention_forward


class LifetimeProbe(nn.Module):
    """A positional encoding that records whether the input of its previous call is still alive when it is
    called again: the normed q must be freed once its encoded copy exists, before k is encoded."""

    def __init__(self):
        super().__init__()
        self.previous = None
        self.alive_at_next_call = []

    def forward(self, x, pos):
        if self.previous is not None:
            self.alive_at_next_call.append(self.previous() is not None)
        self.previous = weakref.ref(x)
        return x * 1.0


def _attention(heads=2, dim=16):
    attn = nn.Module()
    attn.num_heads, attn.head_dim = heads, dim // heads
    attn.qkv, attn.proj = nn.Linear(dim, 3 * dim), nn.Linear(dim, dim)
    attn.q_norm, attn.k_norm = nn.LayerNorm(dim // heads), nn.LayerNorm(dim // heads)  # fresh tensors, not views
    attn.attn_drop, attn.proj_drop = nn.Dropout(0.0), nn.Dropout(0.0)
    return attn.eval()


def _sdpa(q, k, v, heads=None):
    return F.scaled_dot_product_attention(q, k, v)


def _sdpa_in_head_chunks(q, k, v, heads=None):
    return F.scaled_dot_product_attention(q, k, v)


_sdpa_in_head_chunks.takes_head_chunks = True


@pytest.mark.parametrize("attend", [_sdpa, _sdpa_in_head_chunks], ids=["whole-layer", "head-chunks"])
def test_dinov2_forward_frees_the_normed_q_before_encoding_k(attend):
    attn = _attention()
    attn.rope = LifetimeProbe()
    x = torch.randn(1, 6, 16)
    with torch.no_grad():
        dinov2_attention_forward(attn, attend)(x, pos=torch.zeros(1, 6, 2, dtype=torch.long))
    assert attn.rope.alive_at_next_call and not any(attn.rope.alive_at_next_call), \
        "the normed q was still referenced while k's positional encoding ran"


def test_uniception_forward_frees_the_normed_q_before_encoding_k():
    saf3r_mapanything = pytest.importorskip("saf3r_mapanything.adapter")
    attn = _attention()
    attn.custom_positional_encoding = LifetimeProbe()
    attn.use_scalable_softmax = attn.use_entropy_scaling = False
    attn.scale = attn.head_dim ** -0.5
    with torch.no_grad():
        saf3r_mapanything.uniception_attention_forward(attn, _sdpa)(torch.randn(1, 6, 16), xpos=None)
    assert attn.custom_positional_encoding.alive_at_next_call == [False], \
        "the normed q was still referenced while k's positional encoding ran"
