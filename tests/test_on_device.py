"""``benchmarks/on_device.sh``: every step runs (a failing or timed-out one does not stop the rest), steps past the
total time are skipped, and all that the steps wrote comes back as one tarball, packed after every step."""
import os
import signal
import subprocess
import sys
import tarfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _run(tmp_path, steps, **env):
    out, scratch = tmp_path / "out", tmp_path / "scratch"
    env = {**os.environ, "ON_DEVICE_SCRATCH": str(scratch), "ON_DEVICE_INSTALL": "0", **env}
    proc = subprocess.run(["bash", str(ROOT / "benchmarks" / "on_device.sh"), str(out), *steps], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert sorted(p.name for p in out.iterdir()) == ["results.tgz"]
    with tarfile.open(out / "results.tgz") as tar:
        names = {Path(n).as_posix().lstrip("./") for n in tar.getnames()}
    statuses = [line.removeprefix("on_device: exit status ") for line in proc.stdout.splitlines()
                if line.startswith("on_device: exit status")]
    return statuses, names


def test_steps_run_in_order_and_come_back_in_one_tarball(tmp_path):
    statuses, names = _run(tmp_path, ['echo one > $R/a.json', 'exit 3', 'sleep 10',
                                      'mkdir -p $R/sub && echo two > $R/sub/b.json'], ON_DEVICE_STEP_S="2")
    assert statuses == ["0", "3", "124", "0"]
    assert {"a.json", "sub/b.json", "on_device.log", "card_and_commit.txt"} <= names


def test_the_reply_shows_what_a_progress_bar_overwrote_and_leaves_out_bars_and_dumps(tmp_path):
    # A tqdm bar redraws with carriage returns and writes its notes between redraws: the notes show, one a line;
    # the bars and an indented JSON dump do not. on_device.log keeps everything.
    bar = "scan:  10%|#         | 1/10 [00:01<00:09,  1.0layer/s]"
    script = tmp_path / "bar.py"
    script.write_text("import json, sys\n"
                      f"sys.stdout.write({bar!r} + '\\r' + ' ' * 60 + '\\rscene0: 1.5 s\\n' + {bar!r} + '\\r')\n"
                      "print(json.dumps({'rate': 1}, indent=2))\n"
                      "print('done')\n")
    step = f"{sys.executable} {script}"
    out, scratch = tmp_path / "out", tmp_path / "scratch"
    env = {**os.environ, "ON_DEVICE_SCRATCH": str(scratch), "ON_DEVICE_INSTALL": "0"}
    proc = subprocess.run(["bash", str(ROOT / "benchmarks" / "on_device.sh"), str(out), step], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=60)
    shown = proc.stdout.splitlines()
    assert "scene0: 1.5 s" in shown and "done" in shown, proc.stdout
    assert not any("layer/s" in line or "rate" in line for line in shown), proc.stdout
    log = (scratch / "on_device.log").read_text()
    assert "1.0layer/s" in log and '"rate": 1' in log


def test_steps_past_the_total_time_are_skipped_and_the_tarball_is_still_made(tmp_path):
    statuses, names = _run(tmp_path, ['echo never > $R/c.json'], ON_DEVICE_TOTAL_S="5")  # 5 s are kept for packing
    assert statuses == ["skipped (no time left)"] and "c.json" not in names and "on_device.log" in names


def test_a_call_killed_mid_step_still_leaves_the_earlier_steps_packed(tmp_path):
    # The device returns what is under $OUT when a command is killed at its limit: the steps done by then.
    out, scratch = tmp_path / "out", tmp_path / "scratch"
    env = {**os.environ, "ON_DEVICE_SCRATCH": str(scratch), "ON_DEVICE_INSTALL": "0"}
    proc = subprocess.Popen(["bash", str(ROOT / "benchmarks" / "on_device.sh"), str(out), 'echo one > $R/a.json',
                             'touch $R/started && sleep 30', 'echo never > $R/c.json'],
                            cwd=ROOT, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    try:
        for _ in range(200):
            if (scratch / "started").exists():
                break
            time.sleep(0.05)
        assert (scratch / "started").exists()
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=10)
    with tarfile.open(out / "results.tgz") as tar:
        names = {Path(n).as_posix().lstrip("./") for n in tar.getnames()}
    assert "a.json" in names and "c.json" not in names
