"""`original:NAME` profiles: the pinned files of the paper's repository, fetched once into the saf3r cache and
checked against their SHA-256. The network is never used: the cache is seeded from the local copy of the
published files (shared_data.SEED_PROFILES), or the download is served from those bytes."""
import hashlib
import io
import urllib.error
import urllib.request

import pytest

import saf3r_adapters as saf3r
import shared_data
from saf3r_adapters import Saf3rError
from saf3r_adapters.core import original_profiles as O
LOCAL_COPIES = {"vggt": "vggt.json", "pi3": "pi3.json", "da3-giant": "da3-giant.json",
                "da3-giant-adjusted": "da3-giant-adjusted.json"}
EXPECTED = {"vggt": ("vggt", 24, 16), "pi3": ("pi3", 18, 16), "da3-giant": ("da3-giant", 14, 24),
            "da3-giant-adjusted": ("da3-giant", 14, 24)}


def local_bytes(name: str) -> bytes:
    path = shared_data.SEED_PROFILES / LOCAL_COPIES[name]
    if not path.is_file():
        pytest.skip(f"local copy of the original profiles not found at {path} (set SAF3R_TEST_DATA)")
    return path.read_bytes()


@pytest.fixture
def cache(tmp_path, monkeypatch):
    """An empty saf3r cache, online mode, and a network that fails the test if it is used."""
    monkeypatch.setenv("SAF3R_CACHE", str(tmp_path / "cache"))
    for variable in O.OFFLINE_VARIABLES:
        monkeypatch.delenv(variable, raising=False)

    def no_network(*args, **kwargs):
        raise AssertionError("the test tried the network")

    monkeypatch.setattr(urllib.request, "urlopen", no_network)
    return tmp_path / "cache"


def seed_cache(name: str) -> None:
    target = O.cache_path(name)
    target.parent.mkdir(parents=True, exist_ok=True)
    target.write_bytes(local_bytes(name))


def test_the_pinned_checksums_are_those_of_the_published_files():
    for name, entry in O.ORIGINAL_PROFILES.items():
        assert hashlib.sha256(local_bytes(name)).hexdigest() == entry.sha256, name
        assert entry.url == f"https://raw.githubusercontent.com/jndeng/SAF3R/{O.COMMIT}/{entry.path}"


@pytest.mark.parametrize("name", list(O.ORIGINAL_PROFILES))
def test_a_cached_profile_loads_by_name(name, cache):
    seed_cache(name)
    profile = saf3r.load_profile(f"original:{name}")
    assert (profile.model, profile.num_layers, profile.num_heads) == EXPECTED[name]
    assert O.cache_path(name).is_relative_to(cache)


def test_first_use_downloads_once_checks_and_caches(cache, monkeypatch):
    data, calls = local_bytes("vggt"), []

    def serve(url, timeout):
        calls.append((url, timeout))
        return io.BytesIO(data)

    monkeypatch.setattr(urllib.request, "urlopen", serve)
    first = saf3r.load_profile("original:vggt")
    second = saf3r.load_profile("original:vggt")
    assert first.layers == second.layers and first.num_layers == 24
    assert calls == [(O.ORIGINAL_PROFILES["vggt"].url, O.DOWNLOAD_TIMEOUT_S)]  # the second came from the cache
    assert O.cache_path("vggt").read_bytes() == data
    assert not list(O.cache_path("vggt").parent.glob("*.partial"))


def test_a_download_with_other_bytes_is_refused_and_not_cached(cache, monkeypatch):
    monkeypatch.setattr(urllib.request, "urlopen", lambda url, timeout: io.BytesIO(b'{"0": []}'))
    with pytest.raises(Saf3rError, match=r"original:pi3: .* has SHA-256 [0-9a-f]{64}, not the pinned"):
        saf3r.load_profile("original:pi3")
    assert not O.cache_path("pi3").exists()


def test_a_corrupted_cache_file_is_fetched_again(cache, monkeypatch):
    O.cache_path("pi3").parent.mkdir(parents=True)
    O.cache_path("pi3").write_text("{}")
    monkeypatch.setattr(urllib.request, "urlopen", lambda url, timeout: io.BytesIO(local_bytes("pi3")))
    assert saf3r.load_profile("original:pi3").num_layers == 18


def test_unreachable_is_one_line_naming_the_url_and_the_cache_path(cache, monkeypatch):
    def unreachable(url, timeout):
        raise urllib.error.URLError("[Errno -2] Name or service not known")

    monkeypatch.setattr(urllib.request, "urlopen", unreachable)
    with pytest.raises(Saf3rError) as info:
        saf3r.load_profile("original:da3-giant")
    message = str(info.value)
    assert "\n" not in message and O.ORIGINAL_PROFILES["da3-giant"].url in message
    assert str(O.cache_path("da3-giant")) in message and "Name or service not known" in message


def test_offline_mode_does_not_try_the_network(cache, monkeypatch):
    monkeypatch.setenv("HF_HUB_OFFLINE", "1")
    with pytest.raises(Saf3rError, match=r"original:vggt: not in the saf3r cache .* offline mode is on"):
        saf3r.load_profile("original:vggt")  # the fixture's network would raise AssertionError
    seed_cache("vggt")
    assert saf3r.load_profile("original:vggt").num_layers == 24


def test_unknown_name_lists_the_known_ones(cache):
    with pytest.raises(Saf3rError, match=r"original:vggt2: unknown .*original:vggt, original:pi3, original:da3-giant"):
        saf3r.load_profile("original:vggt2")


def test_the_cli_takes_original_names(cache, capsys):
    from saf3r_adapters.cli import main

    seed_cache("pi3")
    assert main(["inspect", "original:pi3"]) == 0
    assert "18 global layers x 16 heads" in capsys.readouterr().out
