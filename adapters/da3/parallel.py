"""Depth Anything 3 under head parallelism (:mod:`saf3r_adapters.running.parallel`): what is not frame-local in DA3.

- Reference view. With at least ``THRESH_FOR_REF_SELECTION`` frames and no camera input, the ViT picks a reference
  view from the class tokens of *all* frames (output of ``blocks[alt_start - 2]``) and moves it to sequence
  position 0 before the global blocks; outputs are put back in input order at the end. Under head parallelism
  the backbone runs with ``ref_view_strategy="first"`` (upstream's own selection, which would see one shard, is
  then the identity), and a hook on ``blocks[alt_start - 2]`` does the whole-sequence version: it all-gathers
  the class tokens (``[B, S, 1, C]``), calls upstream ``select_reference_view`` with the caller's strategy, and
  exchanges frames between ranks so every rank holds its shard of the *reordered* sequence
  (``ParallelRun.exchange_frames``: only the frames that change rank move). The heads run on the reordered
  shards; the final gather puts the outputs back in input order. ``handle.last_anchor`` is the chosen view.
- Camera token: the frame at sequence position 0 gets ``camera_token[:, 0]``, every other frame
  ``camera_token[:, 1]``, by position in the ViT's input; on ranks whose shard does not start at position 0 the
  parameter is replaced, for the backbone's forward, by a copy whose index 0 is index 1.
- Refused: camera input (``extrinsics``: the camera encoder's trunk attends across frames), the 3D-Gaussian
  branch (``infer_gs``), nested models (the metric branch's scale alignment is whole-scene), and outputs with a
  sky mask (DA3's sky post-processing takes a quantile over all frames).
"""
from __future__ import annotations

import torch

from saf3r_adapters import Saf3rError
from saf3r_adapters.running.parallel import FramePlan


class DA3FramePlan(FramePlan):
    images_arg = "x"

    def __init__(self, net, vit, alt_start: int):
        self.net, self.vit, self.alt_start = net, vit, alt_start

    def check(self, args, kwargs):
        for name, position in (("extrinsics", 1), ("intrinsics", 2)):
            if kwargs.get(name) is not None or len(args) > position and args[position] is not None:
                raise Saf3rError(f"DA3 head parallelism: camera input ({name}) is not supported (the camera encoder "
                                 "attends across frames); run it without parallel=")
        if kwargs.get("infer_gs") or len(args) > 4 and args[4]:
            raise Saf3rError("DA3 head parallelism: infer_gs (the 3D-Gaussian branch) is not supported")

    def install(self, model, view):
        from depth_anything_3.model.reference_view_selector import reorder_by_reference, select_reference_view
        from depth_anything_3.utils.constants import THRESH_FOR_REF_SELECTION

        vit = self.vit
        state: dict = {}

        def before_backbone(module, args, kwargs):
            run = view.run
            strategy = kwargs.get("ref_view_strategy", "saddle_balanced")
            reorder = run.shard.num_frames >= THRESH_FOR_REF_SELECTION and kwargs.get("cam_token") is None
            state.update(strategy=strategy if reorder else None)
            if run.shard.start != 0:
                state["camera_token"] = vit._parameters["camera_token"]
                # a plain tensor (not a Parameter): index 0, the reference view's token, := index 1
                vit._parameters["camera_token"] = state["camera_token"][:, 1:2].expand_as(state["camera_token"])
            return args, {**kwargs, "ref_view_strategy": "first"}

        def after_backbone(module, args, output):
            if "camera_token" in state:
                vit._parameters["camera_token"] = state.pop("camera_token")

        def reorder_frames(module, args, output):
            strategy = state.get("strategy")
            if strategy is None:
                return None
            run = view.run
            b = output.shape[0] // run.shard.size
            frames = output.view(b, run.shard.size, *output.shape[1:])
            class_tokens = run.gather_frames(frames[:, :, :1].contiguous(), 1)  # [B, S, 1, C]
            ref = select_reference_view(class_tokens, strategy=strategy)
            positions = torch.arange(run.shard.num_frames, device=ref.device).expand(b, -1)
            order = reorder_by_reference(positions[..., None], ref)[..., 0]  # [B, S]: input frame at position j
            run.frame_order, run.anchor = order, ref
            return run.exchange_frames(frames, order).view_as(output)

        return [self.net.backbone.register_forward_pre_hook(before_backbone, with_kwargs=True),
                self.net.backbone.register_forward_hook(after_backbone, always_call=True),
                vit.blocks[self.alt_start - 2].register_forward_hook(reorder_frames)]

    def gather(self, output, run):
        if "sky" in output:
            raise Saf3rError("DA3 head parallelism: this model predicts a sky mask, whose post-processing takes a "
                             "quantile over all frames; not supported")
        return super().gather(output, run)
