"""Is the Hugging Face Hub reachable? Asked once per process, quickly, before the first Hub access.

Without network huggingface_hub retries each request with back-off (about 26 s of retry lines per model before its
error). A TCP connection to the endpoint with a short timeout answers the same question in milliseconds (no DNS)
to a few seconds; when it fails, Hub offline mode is switched on for this process, so downloads are answered from
the local cache or fail at once with ``LocalEntryNotFoundError``, which callers turn into one line.
"""
from __future__ import annotations

import functools
import os
import socket
from urllib.parse import urlsplit

PROBE_TIMEOUT_S = 3.0
PROXY_VARIABLES = ("HTTPS_PROXY", "https_proxy", "HTTP_PROXY", "http_proxy", "ALL_PROXY", "all_proxy")


@functools.lru_cache(maxsize=None)
def hub_reachable() -> bool:
    """True unless a TCP connection to the Hub endpoint (``HF_ENDPOINT``) fails within :data:`PROBE_TIMEOUT_S`.

    Offline mode already set, or a proxy configured (a direct connection says nothing about the proxy), count as
    reachable: huggingface_hub's own handling applies then.
    """
    from huggingface_hub import constants

    if constants.HF_HUB_OFFLINE or any(os.environ.get(v) for v in PROXY_VARIABLES):
        return True
    url = urlsplit(constants.ENDPOINT)
    port = url.port or (443 if url.scheme == "https" else 80)
    try:
        socket.create_connection((url.hostname, port), timeout=PROBE_TIMEOUT_S).close()
    except OSError:
        return False
    return True


def offline_unless_reachable() -> None:
    """Switch huggingface_hub to offline mode for this process when :func:`hub_reachable` says no."""
    if hub_reachable():
        return
    from huggingface_hub import constants

    os.environ["HF_HUB_OFFLINE"] = "1"  # for libraries that read the variable themselves
    constants.HF_HUB_OFFLINE = True  # huggingface_hub read the variable at import; is_offline_mode() reads this
