"""saf3r adapter for Depth Anything 3 (``depth_anything_3``, PyPI ``depth-anything-3``).

DA3 has no separate aggregator: its cross-view attention lives inside the DINOv2 ViT
``net.backbone.pretrained`` (a ``DinoVisionTransformer``). From block ``alt_start`` on, odd blocks are global
(``[B, S·(1+P), C]``) and even blocks frame-local (``[B·S, 1+P, C]``). Per frame the tokens are
``[camera token, patches]``; the camera token replaces DINO's cls token at block ``alt_start``.

Before block ``alt_start - 1`` the ViT picks a reference view per input (``select_reference_view`` on the output of
block ``alt_start - 2``, when there are at least ``THRESH_FOR_REF_SELECTION`` frames and no camera poses) and moves
it to sequence position 0, so inside the global blocks the anchor is always sequence frame 0; outputs are put back
in input order afterwards.

Module paths (``net`` is the ``DepthAnything3Net``; ``DepthAnything3`` wraps it as ``.model``,
``NestedDepthAnything3Net`` as ``.da3``):

- global attention: ``net.backbone.pretrained.blocks[i].attn`` for ``i >= alt_start`` and odd ``i``;
- token layout: the arguments of ``net.backbone`` (a ``DinoV2``), called as
  ``backbone(x, cam_token=..., export_feat_layers=..., ref_view_strategy=...)`` with x ``[B, S, 3, H, W]``;
- DINO features: the output of ``blocks[alt_start - 1]``, ``[B·S, 1+P, C]``, in reordered frame order;
- reference view: recomputed from the output of ``blocks[alt_start - 2]``.
"""
from __future__ import annotations

import functools
import json
import os
import sys
import warnings
import weakref
from dataclasses import dataclass
from typing import Callable

import torch
from torch import nn

from saf3r_adapters import Anchor, AttnSite, DinoTap, HubAdapter, OriginalModel, frame_attention_sites, Saf3rError
from saf3r_adapters.kit.imaging import IMAGENET_MEAN, IMAGENET_STD
from saf3r_kernels import TokenLayout

from .io import PATCH_SIZE, RESOLUTION

# depth_anything_3 prints INFO lines on stdout, with a level its logger reads once, at import: keep stdout for
# saf3r's own output unless the user sets DA3_LOG_LEVEL.
os.environ.setdefault("DA3_LOG_LEVEL", "WARN")

DEFAULT_REF_VIEW_STRATEGY = "saddle_balanced"  # DepthAnything3Net.forward's default

# Released ViT configurations: (depth, dim, heads) -> size name, and the alt_start of the any-view models.
_VIT_SIZES = {(12, 384, 6): "small", (12, 768, 12): "base", (24, 1024, 16): "large", (40, 1536, 24): "giant"}
_ANYVIEW_ALT_START = {"small": 4, "base": 4, "large": 8, "giant": 13}
# Config names (depth_anything_3/configs/*.yaml) that saf3r can patch; the nested one patches its any-view branch.
MODEL_NAMES = ("da3-small", "da3-base", "da3-large", "da3-giant", "da3nested-giant-large")
# Modules of the 3D-Gaussian branch: their code imports `evo`, which a --no-deps install lacks.
_GS_MODULES = ("gs_head", "gs_adapter")


@dataclass(frozen=True)
class _ViewSelection:
    """How the backbone picks the reference view of the input being run (recorded from the backbone's arguments)."""

    num_frames: int
    strategy: str | None
    """The ``ref_view_strategy``, or None when this input is not reordered (too few frames, or camera poses
    given)."""


class DA3Adapter(HubAdapter):
    name = "da3"
    model_names = MODEL_NAMES
    resolution = RESOLUTION
    # da3-giant: 40 ViT blocks, global from alt_start 13 on at odd indices: 14 global layers of 24 heads.
    original_profile = OriginalModel("da3-giant", 14, 24)
    demo_model = "da3-small"
    requires = ("depth_anything_3", "einops", "omegaconf", "addict")
    install_hint = 'pip install --no-deps depth-anything-3==0.1.1 && pip install einops omegaconf addict safetensors'
    hub_ids = {"da3-small": "depth-anything/DA3-SMALL", "da3-base": "depth-anything/DA3-BASE",
               "da3-large": "depth-anything/DA3-LARGE-1.1", "da3-giant": "depth-anything/DA3-GIANT-1.1",
               "da3nested-giant-large": "depth-anything/DA3NESTED-GIANT-LARGE-1.1"}
    reference_image_hw = dict.fromkeys(MODEL_NAMES, (378, 504))  # 504 on the longest side, DA3's default

    def __init__(self):
        # backbone -> how it selects the reference view for the current input; written by token_layout (the
        # backbone's pre-hook), consumed by the anchor capture hook later in the same forward.
        self._selection: "weakref.WeakKeyDictionary[nn.Module, _ViewSelection]" = weakref.WeakKeyDictionary()

    # ---- identification -------------------------------------------------------------------------------------
    def matches(self, model: nn.Module) -> bool:
        return isinstance(model, _imported_model_classes())

    def model_identity(self, model: nn.Module) -> str:
        """``da3-small`` / ``-base`` / ``-large`` / ``-giant`` for the released any-view configs,
        ``da3nested-<any-view>-<metric>`` for a nested model, else ``da3-custom-d<depth>-<dim>-alt<alt_start>``."""
        net, prefix = _anyview_net(model)
        if prefix.endswith("da3."):
            nested = model.model if prefix.startswith("model.") else model
            metric = nested.da3_metric.backbone.pretrained
            metric_name = _VIT_SIZES.get((metric.n_blocks, metric.embed_dim, metric.num_heads),
                                         f"custom-d{metric.n_blocks}-{metric.embed_dim}")
            return f"da3nested-{_vit_identity(net.backbone.pretrained)[len('da3-'):]}-{metric_name}"
        return _vit_identity(net.backbone.pretrained)

    # ---- the four things the core needs -----------------------------------------------------------------------
    def global_sites(self, model: nn.Module) -> list[AttnSite]:
        net, prefix = _anyview_net(model)
        vit = net.backbone.pretrained
        if vit.alt_start == -1:
            raise Saf3rError(f"{self.model_identity(model)} has no cross-view attention (alt_start=-1: a monocular "
                             "or metric DA3 model such as DA3MONO-LARGE / DA3METRIC-LARGE); saf3r needs an any-view "
                             "model (da3-small/base/large/giant or nested)")
        return [AttnSite(layer=layer, path=f"{prefix}backbone.pretrained.blocks.{i}.attn", module=vit.blocks[i].attn,
                         num_heads=vit.blocks[i].attn.num_heads,
                         head_dim=vit.embed_dim // vit.blocks[i].attn.num_heads)
                for layer, i in enumerate(_global_block_indices(vit))]

    def layout_module(self, model: nn.Module) -> nn.Module:
        return _anyview_net(model)[0].backbone

    def token_layout(self, model: nn.Module, args: tuple, kwargs: dict) -> TokenLayout:
        """Layout of ``backbone(x, cam_token=None, ref_view_strategy="saddle_balanced", ...)``, x ``[B, S, 3, H, W]``
        with H and W multiples of 14: ``S`` frames of ``[camera token, (H/14)·(W/14) patches]``, anchor at sequence
        frame 0 (the reference view is moved there).

        Also records, for the anchor capture later in the same forward, whether and how the backbone selects the
        reference view of this input.
        """
        x = args[0] if args else kwargs.get("x")
        if not isinstance(x, torch.Tensor) or x.ndim != 5 or x.shape[2] != 3:
            got = tuple(x.shape) if isinstance(x, torch.Tensor) else type(x).__name__
            raise Saf3rError(f"DA3 expects images [B, S, 3, H, W], got {got}")
        _, num_frames, _, height, width = x.shape
        if height % PATCH_SIZE or width % PATCH_SIZE:
            raise Saf3rError(f"DA3 input size {height}x{width} (HxW) is not a multiple of the patch size {PATCH_SIZE}; "
                             f"resize to e.g. {height // PATCH_SIZE * PATCH_SIZE}x{width // PATCH_SIZE * PATCH_SIZE}")
        net, _ = _anyview_net(model)
        from depth_anything_3.utils.constants import THRESH_FOR_REF_SELECTION

        reordered = num_frames >= THRESH_FOR_REF_SELECTION and kwargs.get("cam_token") is None
        strategy = kwargs.get("ref_view_strategy", DEFAULT_REF_VIEW_STRATEGY) if reordered else None
        self._selection[net.backbone] = _ViewSelection(num_frames, strategy)
        vit = net.backbone.pretrained
        return TokenLayout(num_frames=num_frames, grid=(height // PATCH_SIZE, width // PATCH_SIZE),
                           special_before=1 + vit.num_register_tokens, anchor_frame=0)

    def dino_tap(self, model: nn.Module) -> DinoTap:
        vit = _anyview_net(model)[0].backbone.pretrained
        return DinoTap(module=vit.blocks[_alt_start(vit) - 1], select=_patch_features)

    def anchor(self, model: nn.Module) -> Anchor:
        """Per input: the reference view that ``select_reference_view`` picks (input frame 0 when the input is not
        reordered), recomputed with the upstream function from the output of ``blocks[alt_start - 2]``, the tensor
        the upstream selection reads."""
        net, _ = _anyview_net(model)
        vit = net.backbone.pretrained
        alt_start = _alt_start(vit)
        if alt_start < 2:
            raise Saf3rError(f"{self.model_identity(model)}: alt_start={alt_start} selects the reference view on the "
                             "patch embedding, which no module outputs; saf3r cannot capture it")
        backbone = net.backbone
        selections = self._selection

        def read(args, kwargs, output: torch.Tensor) -> torch.Tensor | None:
            selection = selections.pop(backbone, None)
            if selection is None:  # the block ran outside a backbone forward
                return None
            batch = output.shape[0] // selection.num_frames
            if selection.strategy is None:
                return torch.zeros(batch, dtype=torch.long, device=output.device)
            from depth_anything_3.model.reference_view_selector import select_reference_view

            tokens = output.reshape(batch, selection.num_frames, *output.shape[1:])
            return select_reference_view(tokens, strategy=selection.strategy)

        return Anchor("per_input", frame=0, capture=(vit.blocks[alt_start - 2], read))

    def frame_parallel(self, model: nn.Module):
        """Whole-sequence reference-view selection, the reference camera token and the refused inputs under head
        parallelism; see :mod:`.parallel`."""
        from depth_anything_3.model.da3 import DepthAnything3Net

        from .parallel import DA3FramePlan

        if not isinstance(model, DepthAnything3Net):
            raise Saf3rError(f"DA3 head parallelism takes a DepthAnything3Net (the any-view net), not "
                             f"{type(model).__name__}")
        vit = model.backbone.pretrained
        alt_start = _alt_start(vit)
        if alt_start < 2:
            raise Saf3rError(f"{self.model_identity(model)}: alt_start={alt_start}: the reference view is selected on "
                             "the patch embedding, which no module outputs")
        return DA3FramePlan(model, vit, alt_start)

    def lean_path(self, model: nn.Module, dtype: torch.dtype | None = None):
        """:func:`saf3r_da3.lean.lean`: the ViT's layer outputs reach the heads without a second copy, and its MLPs
        run over chunks of tokens (the same math; the chunks can change the last bits). The features stay as
        produced whatever ``dtype`` says: DA3's heads read them in fp32."""
        from .lean import lean

        return lean(_anyview_net(model)[0].backbone)

    def frame_sites(self, model: nn.Module) -> list[AttnSite]:
        """The frame-local blocks' attention (the ``frame_blocks`` timing region)."""
        return frame_attention_sites(model, self.timing_regions(model)["frame_blocks"])

    def timing_regions(self, model: nn.Module) -> dict[str, list[nn.Module]]:
        net, _ = _anyview_net(model)
        vit = net.backbone.pretrained  # blocks before alt_start: plain DINOv2; then even = frame, odd = global
        return {"dino_encoder": [vit.patch_embed, *vit.blocks[:vit.alt_start]],
                "frame_blocks": [b for i, b in enumerate(vit.blocks) if i >= vit.alt_start and i % 2 == 0],
                "heads": [module for module in (net.head, net.cam_dec) if module is not None]}

    def attention_forward(self, site: AttnSite, attend) -> Callable:
        """DA3's ``Attention.forward(x, pos=None, attn_mask=None)`` is DINOv2-style (qkv, LayerNorm q/k norms,
        RoPE, SDPA, proj), so the default replacement fits; ``attn_mask`` (never set by DA3's own forward) has no
        sparse counterpart and is refused."""
        from saf3r_adapters.kit.attention import dinov2_attention_forward

        inner = dinov2_attention_forward(site.module, attend)

        def forward(x, pos=None, attn_mask=None):
            if attn_mask is not None:
                raise Saf3rError(f"{site.path}: saf3r-patched DA3 attention does not take attn_mask; remove the "
                                 "patch to run with a mask")
            return inner(x, pos)

        return forward

    # ---- building models ----------------------------------------------------------------------------------------
    def build(self, model_name: str, weights: str, device: str | torch.device = "cpu") -> nn.Module:
        """A ``DepthAnything3Net`` (``NestedDepthAnything3Net`` for ``da3nested-giant-large``) in eval mode.

        Args:
            model_name: one of :data:`MODEL_NAMES`.
            weights: ``"random"`` (random init from the package's config, no download); a Hugging Face Hub id such
                as ``depth-anything/DA3-SMALL``; a local folder with ``model.safetensors`` (and optionally the
                Hub's ``config.json``); or a ``.safetensors`` / ``.pt`` / ``.pth`` file. Keys may carry the
                ``model.`` prefix of the ``DepthAnything3`` wrapper.
            device: where the model goes; ``"meta"`` (random weights only) builds the architecture without
                allocating it, e.g. to check a profile against da3-giant.

        Without the ``evo`` package the 3D-Gaussian branch (giant, nested) is left out, with a warning:
        ``infer_gs=True`` is then unavailable; depth, confidence and cameras are unaffected.
        """
        from saf3r_adapters.kit.weights import load_state_dict, read_state_dict

        self.require_upstream()
        self.check_model_name(model_name)
        device = torch.device(device)
        state = None
        if weights != "random":
            if device.type == "meta":
                raise Saf3rError("the meta device holds no weights; build with weights='random' on meta")
            state = read_state_dict(weights, "DA3", check_config=functools.partial(_check_config, model_name))
        net, dropped = _build_net(model_name, device)
        if state is not None:
            # keys may carry the "model." prefix of the DepthAnything3 wrapper the Hub checkpoints were saved from
            load_state_dict(net, state, weights, strip_prefix="model.", ignore_prefixes=dropped)
        return net.eval()

    def tiny(self) -> nn.Module:
        """A random-init ``DepthAnything3Net`` with a 6-block ViT-S backbone (alt_start 2: global blocks 3 and 5)
        and a narrow DualDPT head, built from the real upstream classes."""
        self.require_upstream()
        from depth_anything_3.model.cam_dec import CameraDec
        from depth_anything_3.model.cam_enc import CameraEnc
        from depth_anything_3.model.da3 import DepthAnything3Net
        from depth_anything_3.model.dinov2.dinov2 import DinoV2
        from depth_anything_3.model.dinov2.vision_transformer import vit_small
        from depth_anything_3.model.dualdpt import DualDPT

        vit_config = dict(alt_start=2, qknorm_start=2, rope_start=2, cat_token=True)
        backbone = DinoV2(name="vits", out_layers=[2, 3, 4, 5], **vit_config)
        # DinoV2 builds the 12-block ViT-S and does not pass `depth` on; swap in a 6-block one of the same class.
        backbone.pretrained = vit_small(img_size=518, patch_size=PATCH_SIZE, depth=6, ffn_layer="mlp", **vit_config)
        head = DualDPT(dim_in=768, output_dim=2, features=16, out_channels=[8, 16, 32, 32])
        return DepthAnything3Net(backbone, head, cam_dec=CameraDec(dim_in=768),
                                 cam_enc=CameraEnc(dim_out=384, trunk_depth=1, num_heads=6)).eval()

    def example_inputs(self, model: nn.Module, num_frames: int, image_hw: tuple[int, int],
                       batch: int = 1) -> tuple[tuple, dict]:
        """``((x,), {})`` with x ``[B, S, 3, H, W]``: random RGB in [0, 1], ImageNet-normalized as DA3 expects."""
        param = next(model.parameters())
        images = torch.rand(batch, num_frames, 3, *image_hw, device=param.device)
        mean = torch.tensor(IMAGENET_MEAN, device=param.device).view(3, 1, 1)
        std = torch.tensor(IMAGENET_STD, device=param.device).view(3, 1, 1)
        return ((images - mean) / std,), {}


# ---- model structure ----------------------------------------------------------------------------------------------
def _imported_model_classes() -> tuple[type, ...]:
    """The DA3 model classes, from the upstream modules already imported (matching must not import them)."""
    classes: tuple[type, ...] = ()
    da3 = sys.modules.get("depth_anything_3.model.da3")
    if da3 is not None:
        classes += (da3.DepthAnything3Net, da3.NestedDepthAnything3Net)
    api = sys.modules.get("depth_anything_3.api")
    if api is not None:
        classes += (api.DepthAnything3,)
    return classes


def _anyview_net(model: nn.Module) -> tuple[nn.Module, str]:
    """``(net, prefix)``: the ``DepthAnything3Net`` holding the cross-view attention, and its name in
    ``model.named_modules()`` plus a dot (``""``, ``"model."``, ``"da3."`` or ``"model.da3."``)."""
    if not isinstance(model, _imported_model_classes()):
        raise Saf3rError(f"not a Depth Anything 3 model: {type(model).__module__}.{type(model).__qualname__}")
    da3 = sys.modules["depth_anything_3.model.da3"]
    prefix = ""
    if not isinstance(model, (da3.DepthAnything3Net, da3.NestedDepthAnything3Net)):  # the DepthAnything3 wrapper
        model, prefix = model.model, "model."
    if isinstance(model, da3.NestedDepthAnything3Net):
        model, prefix = model.da3, prefix + "da3."
    return model, prefix


def _vit_identity(vit: nn.Module) -> str:
    size = _VIT_SIZES.get((vit.n_blocks, vit.embed_dim, vit.num_heads))
    if size is not None and vit.alt_start == _ANYVIEW_ALT_START[size]:
        return f"da3-{size}"
    return f"da3-custom-d{vit.n_blocks}-{vit.embed_dim}-alt{vit.alt_start}"


def _alt_start(vit: nn.Module) -> int:
    if vit.alt_start == -1:
        raise Saf3rError("this DA3 model has no cross-view attention (alt_start=-1)")
    return vit.alt_start


def _global_block_indices(vit: nn.Module) -> list[int]:
    """The rule of ``DinoVisionTransformer._get_intermediate_layers_not_chunked``."""
    return [i for i in range(len(vit.blocks)) if i >= vit.alt_start and i % 2 == 1]


def _patch_features(output: torch.Tensor, layout: TokenLayout) -> torch.Tensor:
    """``[B·S, 1+P, C]`` output of ``blocks[alt_start - 1]`` → ``[B, S, P, C]`` patch features (reordered frames)."""
    if output.shape[1] != layout.tokens_per_frame or output.shape[0] % layout.num_frames:
        raise Saf3rError(f"DA3 DINO tap: block output {tuple(output.shape)} does not fit {layout}")
    frames = output.reshape(output.shape[0] // layout.num_frames, layout.num_frames, *output.shape[1:])
    return frames[:, :, layout.special_before:layout.special_before + layout.num_patches]


# ---- building -----------------------------------------------------------------------------------------------------
def _build_net(model_name: str, device: torch.device) -> tuple[nn.Module, tuple[str, ...]]:
    """Random-init net from ``depth_anything_3/configs/<model_name>.yaml``; also returns the state-dict prefixes
    of the modules left out (the 3D-Gaussian branch when ``evo`` is missing)."""
    with warnings.catch_warnings():  # depth_anything_3.cfg registers an omegaconf resolver the deprecated way
        warnings.simplefilter("ignore", UserWarning)
        from depth_anything_3.cfg import create_object, load_config
    from depth_anything_3.registry import MODEL_REGISTRY

    config = load_config(MODEL_REGISTRY[model_name])
    anyview, prefix = (config.anyview, "da3.") if "anyview" in config else (config, "")
    dropped: tuple[str, ...] = ()
    if any(name in anyview for name in _GS_MODULES) and not _gaussian_branch_importable():
        warnings.warn(f"{model_name}: the 3D-Gaussian branch (gs_head, gs_adapter) is left out, as its code needs the "
                      "`evo` package; infer_gs=True is unavailable (pip install evo to keep it)", stacklevel=3)
        for name in _GS_MODULES:
            anyview.pop(name)
        dropped = tuple(f"{prefix}{name}." for name in _GS_MODULES)
    from saf3r_adapters.kit.weights import construction_device

    with construction_device(device):  # on meta: no memory, DINOv2's drop-path schedule still computed on CPU
        net = create_object(config)
    return net.to(device), dropped


def _gaussian_branch_importable() -> bool:
    try:
        import depth_anything_3.model.gs_adapter  # noqa: F401  (imports evo at module level)
    except ImportError:
        return False
    return True


def _check_config(model_name: str, config_path: str | None, where: str) -> None:
    """The Hub's ``config.json`` (``DepthAnything3(model_name=...)`` arguments) must name ``model_name``."""
    if config_path is None:
        return
    try:
        with open(config_path) as f:
            saved = json.load(f).get("model_name")
    except (OSError, ValueError, AttributeError) as exc:
        raise Saf3rError(f"{where}: unreadable config.json ({exc})") from None
    if saved is not None and saved != model_name:
        raise Saf3rError(f"{where} holds {saved} weights, not {model_name}; build it as {saved}")
