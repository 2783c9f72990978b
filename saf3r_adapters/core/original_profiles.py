"""The original SAF3R profiles by name (``original:vggt``, ``original:pi3``, ``original:da3-giant``), fetched on
first use from the paper's public repository at a pinned commit, checked against pinned SHA-256 sums and cached.

saf3r does not ship these files (they carry no license); it downloads them for the user, as a model's weights are.
Cache: ``$SAF3R_CACHE`` or ``~/.cache/saf3r``, one file per profile at
``<cache>/original-profiles/<commit>/<path in the repository>``. ``HF_HUB_OFFLINE=1`` (or ``SAF3R_OFFLINE=1``)
means cache only, as for the Hugging Face Hub.
"""
from __future__ import annotations

import hashlib
import os
import urllib.error
import urllib.request
from dataclasses import dataclass
from pathlib import Path

from saf3r_adapters.core.errors import Saf3rError

PREFIX = "original:"
REPOSITORY = "jndeng/SAF3R"
COMMIT = "a1957b95e3750dfe51aa62da2feaa9407b820d29"
RAW_URL = "https://raw.githubusercontent.com/{repository}/{commit}/{path}"
DOWNLOAD_TIMEOUT_S = 10.0
OFFLINE_VARIABLES = ("SAF3R_OFFLINE", "HF_HUB_OFFLINE")


@dataclass(frozen=True)
class OriginalProfile:
    """One published profile: its path in :data:`REPOSITORY` at :data:`COMMIT` and the SHA-256 of its bytes."""

    path: str
    sha256: str

    @property
    def url(self) -> str:
        return RAW_URL.format(repository=REPOSITORY, commit=COMMIT, path=self.path)


# The profiles ``configs/sparse_attn/<model>/`` holds at COMMIT (searched on ETH3D train, NMSE).
ORIGINAL_PROFILES = {
    "vggt": OriginalProfile("configs/sparse_attn/vggt/eth3d-train-fltr-calib_cmpmse.json",
                            "d1c348fa2a5933e0d0789515026d478dc0eb21c4a82375ad090ffc164317bfe2"),
    "pi3": OriginalProfile("configs/sparse_attn/pi3/eth3d-train-fltr-calib_cmpmse.json",
                           "03674971b74b1ec360c7eaafc609b0207cefd0a0176812a5009603001622ce31"),
    "da3-giant": OriginalProfile("configs/sparse_attn/da3/eth3d-train-fltr-calib_cmpmse.json",
                                 "f5f808edb97659298b76be8e84fbab08f5b6e54e1fc3356bdb0cffddcbea828c"),
    # the variant the original demo uses (fewer dino_topk heads)
    "da3-giant-adjusted": OriginalProfile("configs/sparse_attn/da3/adjusted_eth3d-train-fltr-calib_cmpmse.json",
                                          "1719b521ebd6855c6ddc85b14fa057b25ded7be5a07ea8cb41ab4028db918acb"),
}


def cache_dir() -> Path:
    """``$SAF3R_CACHE``, else ``~/.cache/saf3r``."""
    return Path(os.environ.get("SAF3R_CACHE") or Path.home() / ".cache" / "saf3r").expanduser()


def cache_path(name: str) -> Path:
    """Where ``original:<name>`` is cached (whether or not it is there yet)."""
    return cache_dir() / "original-profiles" / COMMIT / lookup(name).path


def lookup(name: str) -> OriginalProfile:
    if name not in ORIGINAL_PROFILES:
        raise Saf3rError(f"original:{name}: unknown original SAF3R profile (known: "
                         f"{', '.join(PREFIX + n for n in ORIGINAL_PROFILES)})")
    return ORIGINAL_PROFILES[name]


def _offline() -> bool:
    return any(os.environ.get(v, "") not in ("", "0", "false", "False") for v in OFFLINE_VARIABLES)


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def original_profile_path(name: str) -> Path:
    """The cached file of ``original:<name>``, downloaded first if the cache lacks it (or holds other bytes).

    Raises :class:`Saf3rError` (one line) when it is not cached and cannot be downloaded (offline, unreachable,
    HTTP error), or when the downloaded bytes do not have the pinned checksum.
    """
    entry = lookup(name)
    target = cache_path(name)
    if target.is_file() and _sha256(target.read_bytes()) == entry.sha256:
        return target
    where = f"{PREFIX}{name}"
    if _offline():
        raise Saf3rError(f"{where}: not in the saf3r cache ({target}) and offline mode is on "
                         f"({' or '.join(v + '=1' for v in OFFLINE_VARIABLES)}); download {entry.url} to that path "
                         "where there is network, or pass the file's path as the profile")
    try:
        with urllib.request.urlopen(entry.url, timeout=DOWNLOAD_TIMEOUT_S) as response:
            data = response.read()
    except (urllib.error.URLError, OSError) as exc:
        reason = getattr(exc, "reason", None) or exc
        raise Saf3rError(f"{where}: not in the saf3r cache ({target}) and {entry.url} could not be fetched "
                         f"({reason}); download it to that path where there is network, or pass the file's path "
                         "as the profile") from None
    if _sha256(data) != entry.sha256:
        raise Saf3rError(f"{where}: {entry.url} has SHA-256 {_sha256(data)}, not the pinned {entry.sha256}; "
                         "refusing it")
    target.parent.mkdir(parents=True, exist_ok=True)
    partial = target.with_name(target.name + f".{os.getpid()}.partial")
    partial.write_bytes(data)
    os.replace(partial, target)  # atomic: a concurrent reader sees the old file or the whole new one
    return target
