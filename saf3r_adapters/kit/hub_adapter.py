""":class:`HubAdapter`: the base of adapters whose models are built with published weights and run on image files
through an ``io`` module, so that an adapter states only what is particular to its model."""
from __future__ import annotations

import importlib
import os
from types import ModuleType
from typing import TYPE_CHECKING, Any, Sequence

import torch
from torch import nn

from saf3r_adapters.core.adapter import Adapter
from saf3r_adapters.core.errors import Saf3rError

if TYPE_CHECKING:
    from saf3r_adapters.kit.prediction import Prediction


class HubAdapter(Adapter):
    """An :class:`Adapter` that builds, preprocesses and converts outputs the common way; subclasses set the class
    attributes below (and :class:`Adapter`'s) and implement the model-structure methods (``matches``,
    ``global_sites``, ``token_layout``, ...).

    - :meth:`build`: ``model_names`` check, upstream check, then :func:`saf3r_adapters.kit.weights.build_hub_model`
      on :attr:`model_class` with :meth:`init_kwargs`. Adapters whose upstream class is not a
      ``PyTorchModelHubMixin`` override it and load weights with :func:`saf3r_adapters.kit.weights.read_state_dict`
      and :func:`saf3r_adapters.kit.weights.load_state_dict`, the one weight loader.
    - :meth:`preprocess` and :meth:`predictions`: the functions of the same names in :attr:`io_module`,
      ``preprocess(image_paths, resolution) -> ((args,), kwargs)`` with images ``[1, S, 3, H, W]`` and
      ``predictions(model, outputs, inputs) -> Prediction``.
    """

    model_class: str = ""
    """The upstream model class :meth:`build` constructs, as ``"package.module:Class"`` (an ``nn.Module`` and
    ``PyTorchModelHubMixin``), e.g. ``"vggt.models.vggt:VGGT"``; imported on first build."""
    io_module: str = ""
    """The module holding ``preprocess`` and ``predictions`` (and ``RESOLUTION``, by convention the adapter's
    :attr:`~Adapter.resolution`); default: ``io`` beside the adapter's module (``saf3r_vggt.io``)."""

    def check_model_name(self, model_name: str) -> None:
        """Raise :class:`Saf3rError` listing :attr:`~Adapter.model_names` if ``model_name`` is not one."""
        if model_name not in self.model_names:
            raise Saf3rError(f"{self.name} adapter: unknown model {model_name!r} (known: "
                             f"{', '.join(self.model_names)})")

    def upstream_class(self, model_name: str) -> type:
        """The class :meth:`build` constructs for ``model_name``: :attr:`model_class`, imported after
        :meth:`~Adapter.require_upstream`."""
        if not self.model_class:
            raise Saf3rError(f"adapter {self.name!r} sets no model_class (\"package.module:Class\") to build")
        self.require_upstream()
        module, _, name = self.model_class.partition(":")
        return getattr(importlib.import_module(module), name)

    def init_kwargs(self, model_name: str, weights: str) -> dict[str, Any]:
        """Constructor arguments of :meth:`upstream_class` for ``model_name`` built with ``weights``; default none
        (the class's defaults are the released architecture, and a ``save_pretrained`` folder or Hub repo brings its
        own ``config.json``)."""
        return {}

    def build(self, model_name: str, weights: str, device: str | torch.device = "cpu") -> nn.Module:
        """``model_name`` with ``weights`` (a Hub id, a ``save_pretrained`` folder, a state-dict file or
        ``"random"``; see :func:`saf3r_adapters.kit.weights.build_hub_model`), in eval mode on ``device``."""
        from saf3r_adapters.kit.weights import build_hub_model

        self.check_model_name(model_name)
        model_class = self.upstream_class(model_name)
        return build_hub_model(model_class, weights, device, **self.init_kwargs(model_name, weights))

    def io(self) -> ModuleType:
        """:attr:`io_module`, imported."""
        if self.io_module:
            return importlib.import_module(self.io_module)
        package = type(self).__module__.rpartition(".")[0]
        if not package:
            raise Saf3rError(f"adapter {self.name!r}: no io_module set and its module is not in a package")
        return importlib.import_module(f"{package}.io")

    def preprocess(self, model: nn.Module, image_paths: Sequence[str | os.PathLike],
                   resolution: int | None = None) -> tuple[tuple, dict]:
        """``io.preprocess(image_paths, resolution)``: the model's official preprocessing (see the io module's
        docstring; :attr:`~Adapter.resolution` says what ``resolution`` means)."""
        return self.io().preprocess(image_paths, resolution)

    def predictions(self, model: nn.Module, outputs: Any, inputs: tuple[tuple, dict]) -> "Prediction":
        """``io.predictions(model, outputs, inputs)``."""
        return self.io().predictions(model, outputs, inputs)
