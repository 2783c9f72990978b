"""The device calls BENCHMARKS.md lists ("The next device calls") parse: every ``python benchmarks/X.py ...`` in
their steps is accepted by its script's argument parser, and every ``bash benchmarks/X.sh`` they run exists.

Device time is scarce (a call can wait sessions for a machine), so a misspelt option or choice must fail here, not
there. Each Python command runs in a subprocess whose argparse ends the process right after a successful parse (a
``sitecustomize.py`` put first on its path), with ``$R`` and ``$OUT`` a temporary folder; what a script checks after
parsing is not run.
"""
from __future__ import annotations

import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
STOP_AFTER_PARSE = '''import argparse, os, sys
_parse = argparse.ArgumentParser.parse_args
def _parse_then_stop(self, args=None, namespace=None):
    _parse(self, args, namespace)
    print("parsed", flush=True)
    os._exit(0)
argparse.ArgumentParser.parse_args = _parse_then_stop
'''


def device_call_block(text: str) -> str:
    """The first code block of BENCHMARKS.md's section "The next device calls"."""
    section = re.search(r"^## The next device calls.*?(?=^## )", text, flags=re.S | re.M)
    assert section, "BENCHMARKS.md has no section 'The next device calls'"
    block = re.search(r"^```\n(.*?)^```", section.group(0), flags=re.S | re.M)
    assert block, "the section has no code block"
    return block.group(1)


def step_commands(block: str) -> list[tuple[str, list[str]]]:
    """``(call, argv)`` of every ``python benchmarks/...`` or ``bash benchmarks/...`` command in the steps of the
    block's ``on_device.sh`` calls (leading ``VAR=value`` and ``timeout N`` dropped), in order."""
    commands, call = [], "?"
    for line in block.replace("\\\n", " ").splitlines():
        found = re.match(r"# (call \w+)", line)
        if found:
            call = found.group(1)
        if "benchmarks/on_device.sh" not in line:
            continue
        words = shlex.split(line)
        steps = words[words.index("benchmarks/on_device.sh") + 2:]
        for step in steps:
            for part in re.split(r"&&|\|\||;|\|", step):
                argv = shlex.split(part)
                while argv and re.fullmatch(r"[A-Z_][A-Z0-9_]*=.*", argv[0]):
                    argv = argv[1:]
                if argv[:1] == ["timeout"]:
                    argv = argv[2:]
                if argv[:1] in (["python"], ["bash"]) and len(argv) > 1 and argv[1].startswith("benchmarks/"):
                    commands.append((call, argv))
    return commands


COMMANDS = step_commands(device_call_block((REPO / "BENCHMARKS.md").read_text()))


def test_the_device_calls_are_found():
    calls = {call for call, _ in COMMANDS}
    assert {"call 1n"} <= calls, calls
    assert sum(argv[0] == "python" for _, argv in COMMANDS) >= 3


def parse(argv: list[str], tmp_path: Path) -> subprocess.CompletedProcess:
    """Run ``argv`` (``python benchmarks/X.py ...``) until its arguments are parsed."""
    site = tmp_path / "site"
    site.mkdir(exist_ok=True)
    (site / "sitecustomize.py").write_text(STOP_AFTER_PARSE)
    args = [a.replace("$R", str(tmp_path / "R")).replace("$OUT", str(tmp_path / "OUT")) for a in argv[2:]]
    return subprocess.run([sys.executable, str(REPO / argv[1]), *args], capture_output=True, text=True, cwd=REPO,
                          timeout=120, env={"PATH": "/usr/bin:/bin", "PYTHONPATH": f"{site}:{REPO}",
                                            "HOME": str(tmp_path)})


def parsed(done: subprocess.CompletedProcess) -> bool:
    return done.returncode == 0 and done.stdout.strip().endswith("parsed")


@pytest.mark.parametrize("call,argv", COMMANDS, ids=[f"{call}-{i}-{Path(argv[1]).stem}"
                                                    for i, (call, argv) in enumerate(COMMANDS)])
def test_a_device_step_parses(call, argv, tmp_path):
    assert (REPO / argv[1]).is_file(), f"{call}: {argv[1]} does not exist"
    # A committed input a step names (a profile, a JSON from an earlier run) travels with the checkout.
    for path in (p for arg in argv[2:] for p in re.findall(r"(?:^|=)(benchmarks/[^\s,]+)", arg)):
        assert (REPO / path).exists(), f"{call}: {path} is not in the checkout"
    if argv[0] == "bash":
        return
    done = parse(argv, tmp_path)
    assert parsed(done), f"{call}: {shlex.join(argv)}\n{done.stderr[-2000:]}"


def test_a_misspelt_option_or_choice_does_not_parse(tmp_path):
    good = ["python", "benchmarks/attention_8bit_bench.py", "--out", "$R/a.json", "--frames", "500"]
    assert parsed(parse(good, tmp_path))
    for bad in (good + ["--keyblocks", "64"], good + ["--cases", "stride5"]):  # (argparse takes prefixes)
        done = parse(bad, tmp_path)
        assert not parsed(done) and done.returncode == 2, bad
