"""Triton kernel cases run under the interpreter in child processes, for the test modules that have them
(``test_fast_kernels.py``, ``test_qk_prep.py``, ``test_8bit_attention.py``): ``TRITON_INTERPRET=1`` must be set
before Triton is imported, and setting it in the pytest process would change every other test module. The test
module runs itself as a script in each child (:func:`run_cases`), which prints one JSON line per case; the parent
reads them (:func:`child_results`) and checks each case in a test of its own (:func:`check`). One child runs per CPU
core (up to :data:`MAX_CHILDREN`; the interpreter runs on one core, and the parent only waits), and each case runs
in the first child to claim it: the cases' times differ by 100x, so a fixed split would leave one child working
alone.

A case is ``(name, run, bound)``: ``run()`` returns a value to hold within ``bound``, or with ``bound == "2x"`` a
``(value, baseline)`` pair held to flash-attention's rule, within twice the same-dtype baseline's error (+ fp32 eps).
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

MAX_CHILDREN = 4
CLAIMS_VARIABLE = "SAF3R_INTERPRETER_CLAIMS"
"""A folder shared by the children: a child runs case ``i`` of the list only if it created the file ``i`` there."""


def run_cases(cases) -> None:
    """Child side: run every case no other child has claimed, print its result (or its error) as one JSON line."""
    if os.environ.get("TRITON_INTERPRET") != "1":
        sys.exit("run with TRITON_INTERPRET=1 (the pytest tests do)")
    claims = os.environ.get(CLAIMS_VARIABLE)
    for number, (name, run, bound) in enumerate(cases):
        if claims and not _claim(Path(claims) / str(number)):
            continue
        try:
            value = run()
            if bound == "2x":
                value, baseline = value
                bound = 2 * baseline + 1e-6
            result = {"name": name, "value": value, "bound": bound}
        except Exception as exc:  # reported to the parent test, which fails with the message
            result = {"name": name, "error": f"{type(exc).__name__}: {exc}"}
        print(json.dumps(result), flush=True)


def _claim(path: Path) -> bool:
    """True in the one process that creates ``path`` (an atomic create-if-absent)."""
    try:
        os.close(os.open(path, os.O_CREAT | os.O_EXCL))
    except FileExistsError:
        return False
    return True


def child_results(test_file: str) -> dict[str, dict]:
    """Parent side: run ``test_file`` as the children under the interpreter, their results by case name."""
    pytest.importorskip("triton", reason="Triton kernels need triton (pip install 'saf3r[fast]')")
    path = Path(test_file).resolve()
    claims = tempfile.TemporaryDirectory()
    env = {**os.environ, "TRITON_INTERPRET": "1", CLAIMS_VARIABLE: claims.name}
    children = []
    for _ in range(max(1, min(MAX_CHILDREN, os.cpu_count() or 1))):
        # output into files: a child filling a pipe nobody reads yet would stall
        stdout, stderr = tempfile.TemporaryFile("w+"), tempfile.TemporaryFile("w+")
        children.append((subprocess.Popen([sys.executable, str(path)], env=env, stdout=stdout, stderr=stderr,
                                          text=True, cwd=path.parent), stdout, stderr))
    results = {}
    try:
        for child, stdout, stderr in children:
            returncode = child.wait(timeout=600)
            stdout.seek(0)
            stderr.seek(0)
            if returncode != 0:
                pytest.fail(f"interpreter child failed ({returncode}):\n{stderr.read()[-4000:]}")
            # Upstream code may print to stdout too (π³: "Warning, cannot find cuda-compiled version of RoPE2D
            # ..."): only the JSON lines are results.
            lines = (line for line in stdout.read().splitlines() if line.startswith("{"))
            results.update((r["name"], r) for r in map(json.loads, lines))
    finally:
        for child, stdout, stderr in children:
            child.kill()
            child.wait()
            stdout.close()
            stderr.close()
        claims.cleanup()
    return results


def check(results: dict[str, dict], name: str) -> None:
    """The case ``name`` ran, raised nothing, and holds its bound."""
    assert name in results, f"case {name} did not run (cases: {sorted(results)})"
    result = results[name]
    assert "error" not in result, result.get("error")
    assert result["value"] <= result["bound"], f"{name}: {result['value']:.3g} > {result['bound']:.3g}"
