"""Shared fixtures of the saf3r test suite."""
import pytest

import toy_adapter
from saf3r_adapters.core import registry
@pytest.fixture
def toy_registry(monkeypatch):
    """The process-wide registry with entry-point autoloading off and only the toy plugin registered; the next
    test gets a freshly loaded registry."""
    monkeypatch.setenv("SAF3R_DISABLE_PLUGIN_AUTOLOAD", "1")
    registry.reset_registry()
    reg = registry.get_registry()
    reg.register_plugin(toy_adapter, "toy")
    yield reg
    registry.reset_registry()


@pytest.fixture
def toy_model():
    return toy_adapter.ToyAdapter().tiny()
