"""saf3r_adapters.kit.weights: building a PyTorchModelHubMixin model from a Hub id, a local folder or file, or random
init — every failure one Saf3rError. Uses a small mixin model; VGGT/π³ specifics are in their own tests."""
import pytest
import torch
from huggingface_hub import PyTorchModelHubMixin
from torch import nn

from saf3r_adapters import Saf3rError
from saf3r_adapters.kit.weights import build_hub_model


class Small(nn.Module, PyTorchModelHubMixin):
    def __init__(self, width: int = 4):
        super().__init__()
        self.linear = nn.Linear(width, width)
        self.drop_path = [x.item() for x in torch.linspace(0, 0.1, 2)]  # as DINOv2 builds its schedule
        self.register_buffer("mean", torch.FloatTensor([0.5]), persistent=False)  # as VGGT's aggregator does


@pytest.fixture
def trained():
    torch.manual_seed(0)
    return Small()


def test_random_init_in_eval_mode_on_the_device():
    model = build_hub_model(Small, "random", "cpu")
    assert not model.training and model.linear.weight.device.type == "cpu"


def test_random_init_on_the_meta_device_builds_the_architecture_only():
    model = build_hub_model(Small, "random", "meta")
    assert model.linear.weight.is_meta and model.mean.is_meta and model.drop_path == pytest.approx([0.0, 0.1])


def test_save_pretrained_folder(trained, tmp_path):
    trained.save_pretrained(tmp_path / "small")
    model = build_hub_model(Small, str(tmp_path / "small"))
    assert torch.equal(model.linear.weight, trained.linear.weight)


@pytest.mark.parametrize("suffix", [".safetensors", ".pt"])
def test_state_dict_file(trained, tmp_path, suffix):
    path = tmp_path / f"small{suffix}"
    if suffix == ".safetensors":
        from safetensors.torch import save_file

        save_file(trained.state_dict(), str(path))
    else:
        torch.save(trained.state_dict(), path)
    assert torch.equal(build_hub_model(Small, str(path)).linear.bias, trained.linear.bias)


def test_a_checkpoint_that_does_not_fit(tmp_path):
    torch.save(Small(width=3).state_dict(), tmp_path / "other.pt")
    with pytest.raises(Saf3rError, match="does not fit Small"):
        build_hub_model(Small, str(tmp_path / "other.pt"))
    torch.save({"linear.weight": torch.zeros(4, 4)}, tmp_path / "partial.pt")
    with pytest.raises(Saf3rError, match="1 missing key"):
        build_hub_model(Small, str(tmp_path / "partial.pt"))


def test_a_file_that_is_no_state_dict(tmp_path):
    (tmp_path / "broken.pt").write_bytes(b"not a checkpoint")
    with pytest.raises(Saf3rError, match="cannot read a state dict"):
        build_hub_model(Small, str(tmp_path / "broken.pt"))


def test_missing_paths_and_bad_ids(tmp_path):
    with pytest.raises(Saf3rError, match="no such file"):
        build_hub_model(Small, str(tmp_path / "missing.safetensors"))
    with pytest.raises(Saf3rError, match="neither a local file or folder nor a Hub repo id"):
        build_hub_model(Small, "not a/valid/repo id")


def test_hub_id_offline(monkeypatch, tmp_path):
    from huggingface_hub import constants

    monkeypatch.setattr(constants, "HF_HUB_OFFLINE", True)
    monkeypatch.setattr(constants, "HF_HUB_CACHE", str(tmp_path))
    with pytest.raises(Saf3rError, match="not in the local Hugging Face cache"):
        build_hub_model(Small, "org/small")


class Tied(nn.Module):
    """Two modules sharing one weight, as DA3's heads share tensors."""

    def __init__(self):
        super().__init__()
        self.a = nn.Linear(4, 4, bias=False)
        self.b = nn.Linear(4, 4, bias=False)
        self.b.weight = self.a.weight


def test_a_checkpoint_storing_tied_tensors_once_loads(tmp_path):
    from safetensors.torch import save_model

    from saf3r_adapters.kit.weights import load_state_dict, read_state_dict

    torch.manual_seed(0)
    saved = Tied()
    save_model(saved, str(tmp_path / "model.safetensors"))  # keeps one name of the tied pair
    state = read_state_dict(str(tmp_path), "Tied")
    assert len(state) == 1
    model = Tied()
    load_state_dict(model, state, "tied")
    assert torch.equal(model.b.weight, saved.a.weight)
    untied = nn.Sequential(nn.Linear(4, 4, bias=False), nn.Linear(4, 4, bias=False))
    with pytest.raises(Saf3rError, match="1 missing key"):
        load_state_dict(untied, {"0.weight": saved.a.weight}, "untied")


def test_a_wrapper_prefix_is_stripped_and_left_out_modules_ignored():
    from saf3r_adapters.kit.weights import load_state_dict

    torch.manual_seed(0)
    trained = Small()
    state = {f"model.{key}": value for key, value in trained.state_dict().items()}
    state["model.gs_head.weight"] = torch.zeros(1)
    model = Small()
    load_state_dict(model, state, "wrapped", strip_prefix="model.", ignore_prefixes=("gs_head.",))
    assert torch.equal(model.linear.weight, trained.linear.weight)
    with pytest.raises(Saf3rError, match="1 unexpected key"):
        load_state_dict(Small(), state, "wrapped", strip_prefix="model.")


def test_folder_without_model_safetensors_and_a_config_check(tmp_path):
    from saf3r_adapters.kit.weights import read_state_dict

    with pytest.raises(Saf3rError, match="no model.safetensors in this folder"):
        read_state_dict(str(tmp_path), "Small")
    Small(width=4).save_pretrained(tmp_path / "small")
    assert (tmp_path / "small" / "config.json").is_file()
    seen = []
    read_state_dict(str(tmp_path / "small"), "Small", check_config=lambda path, where: seen.append((path, where)))
    assert seen == [(str(tmp_path / "small" / "config.json"), str(tmp_path / "small"))]
    with pytest.raises(Saf3rError, match="not a file, a folder, a Hub id"):
        read_state_dict("not a hub id!", "Small")
