"""saf3r's pinned-allocator setting (``saf3r_kernels.pinned``): set once per process at the first park of a CUDA
tensor, with the user's allocator settings kept, never over their own pinned settings or an opt-out; a torch that
refuses it warns and parking goes on. The setter is replaced by a recorder (no GPU here)."""
import pytest
import torch

from saf3r_kernels import pinned
from saf3r_kernels.context import ParkedTensors


@pytest.fixture
def applied(monkeypatch):
    """The settings strings saf3r hands torch, in order; a fresh process's state."""
    calls = []
    monkeypatch.setattr(pinned, "_decided", None)
    monkeypatch.setattr(torch._C, "_accelerator_setAllocatorSettings", calls.append, raising=False)
    for name in (*pinned.CONF_VARIABLES, pinned.OPT_OUT):
        monkeypatch.delenv(name, raising=False)
    return calls


def test_set_once_per_process(applied):
    assert pinned.use_host_register() is True
    assert pinned.use_host_register() is True
    assert applied == ["pinned_use_cuda_host_register:True,pinned_num_register_threads:8"]


@pytest.mark.parametrize("variable", pinned.CONF_VARIABLES)
def test_the_users_settings_are_kept(applied, monkeypatch, variable):
    monkeypatch.setenv(variable, "expandable_segments:True")
    assert pinned.use_host_register() is True
    assert applied == ["expandable_segments:True,pinned_use_cuda_host_register:True,pinned_num_register_threads:8"]


@pytest.mark.parametrize("conf", ["pinned_use_cuda_host_register:False", "pinned_num_register_threads:4"])
def test_the_users_own_pinned_settings_win(applied, monkeypatch, conf):
    monkeypatch.setenv("PYTORCH_CUDA_ALLOC_CONF", conf)
    assert pinned.use_host_register() is False
    assert applied == []


def test_opt_out(applied, monkeypatch):
    monkeypatch.setenv(pinned.OPT_OUT, "0")
    assert pinned.use_host_register() is False
    assert applied == []


def test_a_bad_opt_out_value_is_named(applied, monkeypatch):
    monkeypatch.setenv(pinned.OPT_OUT, "yes")
    with pytest.raises(ValueError, match=r"^SAF3R_PINNED_HOST_REGISTER='yes': expected 0 or 1$"):
        pinned.use_host_register()


def test_a_refusing_torch_warns_once_and_keeps_its_default(applied, monkeypatch):
    def refuse(settings):
        raise RuntimeError("Unrecognized key")

    monkeypatch.setattr(torch._C, "_accelerator_setAllocatorSettings", refuse, raising=False)
    with pytest.warns(UserWarning, match="torch refused the pinned-allocator settings"):
        assert pinned.use_host_register() is False
    assert pinned.use_host_register() is False  # decided: no second warning, no second try


def test_only_parking_a_cuda_tensor_sets_it(applied, monkeypatch):
    class OnCpu(ParkedTensors):  # parks CPU tensors (no pinned memory here)
        parks = staticmethod(lambda value: True)
        host_buffer = staticmethod(lambda value: torch.empty_like(value))

    store = OnCpu()
    store.fetch("index", lambda: torch.arange(4))
    store.park()
    assert applied == []  # a CPU tensor: nothing pinned, nothing set
    cuda_like = torch.arange(4)
    monkeypatch.setattr(torch.Tensor, "is_cuda", property(lambda self: True))
    store._copy_to_host(cuda_like)
    assert applied == ["pinned_use_cuda_host_register:True,pinned_num_register_threads:8"]


def test_a_bad_opt_out_value_fails_at_patch_time(applied, monkeypatch, toy_registry, toy_model):
    import saf3r_adapters as saf3r
    from saf3r_adapters import Saf3rError

    monkeypatch.setenv(pinned.OPT_OUT, "yes")
    with pytest.raises(Saf3rError, match=r"^SAF3R_PINNED_HOST_REGISTER='yes': expected 0 or 1$"):
        saf3r.patch(toy_model, "dense")
    assert not any("forward" in m.__dict__ for m in toy_model.modules())  # nothing left patched
