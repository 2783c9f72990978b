"""Triton kernel cases run under the interpreter in one child process, for the test modules that have them
(``test_fast_kernels.py``, ``test_qk_prep.py``): ``TRITON_INTERPRET=1`` must be set before Triton is imported, and
setting it in the pytest process would change every other test module. The test module runs itself as a script in
the child (:func:`run_cases`), which prints one JSON line per case; the parent reads them (:func:`child_results`) and
checks each case in a test of its own (:func:`check`).

A case is ``(name, run, bound)``: ``run()`` returns a value to hold within ``bound``, or with ``bound == "2x"`` a
``(value, baseline)`` pair held to flash-attention's rule, within twice the same-dtype baseline's error (+ fp32 eps).
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest


def run_cases(cases) -> None:
    """Child side: run every case, print its result (or its error) as one JSON line."""
    if os.environ.get("TRITON_INTERPRET") != "1":
        sys.exit("run with TRITON_INTERPRET=1 (the pytest tests do)")
    for name, run, bound in cases:
        try:
            value = run()
            if bound == "2x":
                value, baseline = value
                bound = 2 * baseline + 1e-6
            result = {"name": name, "value": value, "bound": bound}
        except Exception as exc:  # reported to the parent test, which fails with the message
            result = {"name": name, "error": f"{type(exc).__name__}: {exc}"}
        print(json.dumps(result), flush=True)


def child_results(test_file: str) -> dict[str, dict]:
    """Parent side: run ``test_file`` as the child under the interpreter, its results by case name."""
    pytest.importorskip("triton", reason="Triton kernels need triton (pip install 'saf3r[fast]')")
    path = Path(test_file).resolve()
    proc = subprocess.run([sys.executable, str(path)], env={**os.environ, "TRITON_INTERPRET": "1"},
                          capture_output=True, text=True, timeout=600, cwd=path.parent)
    if proc.returncode != 0:
        pytest.fail(f"interpreter child failed ({proc.returncode}):\n{proc.stderr[-4000:]}")
    # Upstream code may print to stdout too (π³: "Warning, cannot find cuda-compiled version of RoPE2D ..."): only
    # the JSON lines are results.
    return {r["name"]: r for r in map(json.loads, (line for line in proc.stdout.splitlines() if line.startswith("{")))}


def check(results: dict[str, dict], name: str) -> None:
    """The case ``name`` ran, raised nothing, and holds its bound."""
    assert name in results, f"case {name} did not run (cases: {sorted(results)})"
    result = results[name]
    assert "error" not in result, result.get("error")
    assert result["value"] <= result["bound"], f"{name}: {result['value']:.3g} > {result['bound']:.3g}"
