"""The saf3r adapter for VGGT (facebookresearch/vggt, tested at commit 44b3afbd).

VGGT's aggregator alternates frame blocks and global blocks (``aggregator.global_blocks[i]``, 24 in VGGT-1B). Global
block i sees ``[B, S·P, C]`` with every frame laid out as ``[camera (1), register (4), patches (h·w)]``; frame 0
has its own camera/register tokens (``camera_token[:, 0]``), so frame 0 is the model's anchor and its world frame.
The attention module is ``vggt.layers.attention.Attention``: ``forward(x, pos=None)`` with qkv, LayerNorm q/k
norms, 2D RoPE (``pos`` ``[B, N, 2]``) and ``F.scaled_dot_product_attention``. The same class also serves frame
blocks, the DINO backbone and the camera head, so only the global blocks' instances are patched.
"""
from __future__ import annotations

import sys

import torch
from torch import nn

from saf3r_adapters import Anchor, AttnSite, DinoTap, HubAdapter, OriginalModel, frame_attention_sites
from saf3r_adapters.kit.vit import dinov2_patch_tokens, images_layout
from saf3r_kernels import TokenLayout

from .io import RESOLUTION

UPSTREAM_COMMIT = "44b3afbd1869d8bde4894dd8ea1e293112dd5eba"
HUB_ID = "facebook/VGGT-1B"
RELEASED = {"num_layers": 24, "num_heads": 16, "embed_dim": 1024}
"""The one released size (VGGT-1B)."""


class VGGTAdapter(HubAdapter):
    name = "vggt"
    model_names = ("vggt",)
    model_class = "vggt.models.vggt:VGGT"
    hub_ids = {"vggt": HUB_ID}
    reference_image_hw = {"vggt": (392, 518)}
    resolution = RESOLUTION
    original_profile = OriginalModel("vggt", RELEASED["num_layers"], RELEASED["num_heads"])
    requires = ("vggt",)
    install_hint = f'pip install --no-deps "vggt @ git+https://github.com/facebookresearch/vggt@{UPSTREAM_COMMIT}"'
    upstream_on_pypi = False

    def matches(self, model: nn.Module) -> bool:
        module = sys.modules.get("vggt.models.vggt")
        return module is not None and isinstance(model, module.VGGT)

    def model_identity(self, model: nn.Module) -> str:
        agg = model.aggregator
        size = {"num_layers": len(agg.global_blocks), "num_heads": agg.global_blocks[0].attn.num_heads,
                "embed_dim": agg.camera_token.shape[-1]}
        if size == RELEASED:
            return "vggt"
        return "vggt-{num_layers}l-{num_heads}h-{embed_dim}d".format(**size)

    def global_sites(self, model: nn.Module) -> list[AttnSite]:
        return [AttnSite(layer=i, path=f"aggregator.global_blocks.{i}.attn", module=block.attn,
                         num_heads=block.attn.num_heads, head_dim=block.attn.head_dim)
                for i, block in enumerate(model.aggregator.global_blocks)]

    def layout_module(self, model: nn.Module) -> nn.Module:
        # VGGT.forward accepts [S, 3, H, W] too; the aggregator always gets [B, S, 3, H, W].
        return model.aggregator

    def token_layout(self, model: nn.Module, args: tuple, kwargs: dict) -> TokenLayout:
        """Layout from the aggregator input ``images [B, S, 3, H, W]``: per frame 1 camera + 4 register tokens
        (``aggregator.patch_start_idx``) before the ``H/14 × W/14`` patches."""
        agg = model.aggregator
        images = args[0] if args else kwargs["images"]
        return images_layout(images, agg.patch_size, special_before=agg.patch_start_idx, model="VGGT")

    def dino_tap(self, model: nn.Module) -> DinoTap:
        return DinoTap(module=model.aggregator.patch_embed, select=dinov2_patch_tokens)

    def anchor(self, model: nn.Module) -> Anchor:
        return Anchor("static", 0)

    def frame_parallel(self, model: nn.Module):
        """Frame-0 camera/register tokens and the cross-frame camera head under head parallelism; see
        :mod:`.parallel`."""
        from .parallel import VGGTFramePlan

        return VGGTFramePlan()

    def frame_sites(self, model: nn.Module) -> list[AttnSite]:
        """The frame-local blocks' attention (the ``frame_blocks`` timing region)."""
        return frame_attention_sites(model, self.timing_regions(model)["frame_blocks"])

    def timing_regions(self, model: nn.Module) -> dict[str, list[nn.Module]]:
        agg = model.aggregator
        heads = [model.camera_head, model.depth_head, model.point_head]
        return {"dino_encoder": [agg.patch_embed], "frame_blocks": list(agg.frame_blocks),
                "heads": [head for head in heads if head is not None]}

    def lean_path(self, model: nn.Module, dtype: torch.dtype | None = None):
        """:func:`saf3r_vggt.lean.lean`: the aggregator keeps only the layer outputs the heads read."""
        from .lean import lean

        return lean(model, dtype=dtype)

    def tiny(self) -> nn.Module:
        """A random-init VGGT of the real classes, small enough for CPU tests: aggregator of 4 frame + 4 global
        blocks (dim 64, 4 heads of 16), a 1-block DINOv2 patch embed with 4 registers, camera head (trunk depth 1),
        depth and point DPT heads reading all 4 layers; no track head."""
        self.require_upstream()
        from functools import partial

        from vggt.heads.camera_head import CameraHead
        from vggt.heads.dpt_head import DPTHead
        from vggt.layers.attention import MemEffAttention
        from vggt.layers.block import Block
        from vggt.layers.vision_transformer import DinoVisionTransformer
        from vggt.models.aggregator import Aggregator
        from vggt.models.vggt import VGGT

        dim, heads, depth, image_size = 64, 4, 4, 56
        # VGGT.__init__ fixes depth and heads at the released size; build the same submodules at a small size.
        model = VGGT.__new__(VGGT)
        nn.Module.__init__(model)
        model.aggregator = Aggregator(img_size=image_size, embed_dim=dim, depth=depth, num_heads=heads,
                                      patch_embed="conv")
        # The released aggregator's patch embed is a DINOv2 ViT returning a dict (x_norm_patchtokens, ...), built
        # by __build_patch_embed__ with these arguments; only its size differs here.
        model.aggregator.patch_embed = DinoVisionTransformer(
            img_size=image_size, patch_size=14, embed_dim=dim, depth=1, num_heads=heads, mlp_ratio=4,
            block_fn=partial(Block, attn_class=MemEffAttention), num_register_tokens=4, interpolate_antialias=True,
            interpolate_offset=0.0, block_chunks=0, init_values=1.0)
        model.aggregator.patch_embed.mask_token.requires_grad_(False)
        model.camera_head = CameraHead(dim_in=2 * dim, trunk_depth=1, num_heads=heads)
        dpt = dict(dim_in=2 * dim, features=8, out_channels=[4, 8, 8, 8], intermediate_layer_idx=list(range(depth)))
        model.point_head = DPTHead(output_dim=4, activation="inv_log", conf_activation="expp1", **dpt)
        model.depth_head = DPTHead(output_dim=2, activation="exp", conf_activation="expp1", **dpt)
        model.track_head = None
        return model.eval()

