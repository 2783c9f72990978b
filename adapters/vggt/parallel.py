"""VGGT under head parallelism (:mod:`saf3r_adapters.running.parallel`): what is not frame-local in VGGT.

- Frame 0 is special: the aggregator gives it its own camera and register tokens (``camera_token[:, 0]``,
  ``register_token[:, 0]``; every other frame gets index 1), chosen by position in the aggregator's input. A rank
  whose shard does not start at frame 0 would give its first frame the frame-0 tokens, so for the aggregator's
  forward on such a rank both parameters are replaced by copies whose index 0 is index 1.
- The camera head's trunk attends across frames (``[B, S, C]`` camera tokens), so it runs on the camera tokens of
  all frames (all-gathered: ``[B, S, 1, 2C]``, tiny next to the patch tokens) on every rank; its outputs are cut
  back to this rank's frames and gathered again with the other outputs.
- The track head follows query points of frame 0 through all frames: refused (``query_points``).
"""
from __future__ import annotations

from saf3r_adapters import Saf3rError
from saf3r_adapters.running.parallel import FramePlan, map_tensors

_FIRST_FRAME_PARAMETERS = ("camera_token", "register_token")


class VGGTFramePlan(FramePlan):
    images_arg = "images"

    def check(self, args, kwargs):
        if kwargs.get("query_points") is not None or len(args) > 1 and args[1] is not None:
            raise Saf3rError("VGGT head parallelism: the track head (query_points) follows frame-0 points through "
                             "all frames and is not supported; run tracking without parallel=")

    def install(self, model, view):
        agg = model.aggregator
        saved = {}

        def first_frame_tokens_off(module, args):
            if view.run.shard.start == 0:
                return
            for name in _FIRST_FRAME_PARAMETERS:
                param = agg._parameters[name]
                saved[name] = param
                # index 0 (frame 0's token) := index 1 (every other frame's); a plain tensor, not a Parameter, so
                # the swap is invisible to state_dict / parameters() users between forwards
                agg._parameters[name] = param[:, 1:2].expand_as(param)

        def first_frame_tokens_back(module, args, output):
            for name, param in saved.items():
                agg._parameters[name] = param
            saved.clear()

        def all_camera_tokens(module, args, kwargs):
            tokens_list = args[0] if args else kwargs["aggregated_tokens_list"]
            camera = view.run.gather_frames(tokens_list[-1][:, :, :1].contiguous(), 1)  # [B, S, 1, 2C]
            rest = args[1:] if args else ()
            kwargs = {k: v for k, v in kwargs.items() if k != "aggregated_tokens_list"}
            return ([camera], *rest), kwargs

        def own_frames(module, args, output):
            return map_tensors(output, lambda x: view.run.shard.local(x, 1))

        hooks = [agg.register_forward_pre_hook(first_frame_tokens_off),
                 agg.register_forward_hook(first_frame_tokens_back, always_call=True)]
        if getattr(model, "camera_head", None) is not None:
            hooks += [model.camera_head.register_forward_pre_hook(all_camera_tokens, with_kwargs=True),
                      model.camera_head.register_forward_hook(own_frames)]
        return hooks
