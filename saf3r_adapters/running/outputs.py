"""Where saf3r writes: one rule for every command's output, a folder (run, demo) or a file (profile, eval, inspect).

- A missing target is created, missing parent folders included.
- An existing target is refused unless ``overwrite``; then only what saf3r wrote is replaced. A folder keeps a
  manifest (``.saf3r-manifest.json``) of the entries saf3r put there; other files are never touched.
- A target that is, or holds, one of the command's inputs is refused, ``overwrite`` or not.
- Output is written to a hidden stage beside the target and moved in only when the command succeeds, so an error
  or Ctrl-C leaves the target as it was.
"""
from __future__ import annotations

import json
import os
import shutil
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Iterable, Iterator

from saf3r_adapters.core.errors import Saf3rError

MANIFEST = ".saf3r-manifest.json"


def _is_within(path: Path, folder: Path) -> bool:
    return path == folder or folder in path.parents


def check_not_inputs(target: Path, inputs: Iterable[str | os.PathLike], option: str) -> None:
    """Refuse a target that is one of ``inputs`` or a folder holding one (at any depth)."""
    resolved = target.resolve()
    for item in inputs:
        item = Path(item).expanduser().resolve()
        if _is_within(item, resolved):
            what = "is" if item == resolved else "holds"
            raise Saf3rError(f"{option} {target}: {what} the input {item}; saf3r never writes over its inputs, "
                             f"choose another {option}")


def _make_parent(target: Path, option: str) -> None:
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise Saf3rError(f"{option} {target}: cannot create its parent folder ({exc.strerror or exc})") from None


def _read_manifest(folder: Path) -> list[str]:
    path = folder / MANIFEST
    if not path.is_file():
        return []
    try:
        names = json.loads(path.read_text()).get("written", [])
    except (OSError, ValueError, AttributeError):
        return []
    # Only plain names of this folder: a hand-edited manifest must not reach outside it.
    return [n for n in names if isinstance(n, str) and n not in ("", ".", "..") and "/" not in n and "\\" not in n]


@contextmanager
def output_folder(out: str | os.PathLike, overwrite: bool = False, inputs: Iterable[str | os.PathLike] = (),
                  option: str = "--out") -> Iterator[Path]:
    """A stage folder whose entries become entries of ``out`` when the block succeeds.

    ``out`` may be missing or empty; if it holds anything, ``overwrite`` must be set, and then the entries of the
    previous saf3r run (its manifest) are replaced and everything else in ``out`` is kept. A new entry whose name
    is taken by a file saf3r did not write is refused. On any exception the stage is deleted and ``out`` is as it
    was."""
    out = Path(out).expanduser()
    if out.exists() and not out.is_dir():
        raise Saf3rError(f"{option} {out}: exists and is not a folder")
    check_not_inputs(out, inputs, option)
    existing = sorted(p.name for p in out.iterdir()) if out.is_dir() else []
    if existing and not overwrite:
        raise Saf3rError(f"{option} {out}: folder exists and is not empty; choose a new folder or pass --overwrite "
                         f"(which replaces only what saf3r wrote there)")
    _make_parent(out, option)
    stage = Path(tempfile.mkdtemp(prefix=f".{out.name}.partial-", dir=out.parent))
    umask = os.umask(0)
    os.umask(umask)
    stage.chmod(0o777 & ~umask)  # mkdtemp makes it private; the result should look like any new folder
    try:
        yield stage
        written = sorted(p.name for p in stage.iterdir() if p.name != MANIFEST)
        ours = set(_read_manifest(out)) if out.is_dir() else set()
        clashes = [n for n in written if (out / n).exists() and n not in ours] if out.is_dir() else []
        if clashes:
            raise Saf3rError(f"{option} {out}: already holds {', '.join(clashes)}, which saf3r did not write; "
                             f"nothing was changed, choose a new folder")
        (stage / MANIFEST).write_text(json.dumps({"written": written}, indent=1))
    except BaseException:
        shutil.rmtree(stage, ignore_errors=True)
        raise
    if not out.exists():
        stage.rename(out)
        return
    # Move the previous run's entries aside, then the new ones in; the old ones are deleted last.
    trash = Path(tempfile.mkdtemp(prefix=f".{out.name}.old-", dir=out.parent))
    for name in sorted(ours | {MANIFEST}):
        if (out / name).exists() or (out / name).is_symlink():
            (out / name).rename(trash / name)
    for name in [*written, MANIFEST]:
        (stage / name).rename(out / name)
    stage.rmdir()
    shutil.rmtree(trash, ignore_errors=True)


@contextmanager
def output_file(target: str | os.PathLike, overwrite: bool = False, inputs: Iterable[str | os.PathLike] = (),
                option: str = "--out") -> Iterator[Path]:
    """A temporary path (same folder and suffix as ``target``) that replaces ``target`` when the block succeeds.

    An existing ``target`` is refused unless ``overwrite``; a folder or an input never is replaced. On any exception
    the temporary file is deleted and ``target`` is as it was."""
    target = Path(target).expanduser()
    if target.is_dir():
        raise Saf3rError(f"{option} {target}: is a folder; give a file name")
    check_not_inputs(target, inputs, option)
    if target.exists() and not overwrite:
        raise Saf3rError(f"{option} {target}: file exists; choose a new name or pass --overwrite")
    _make_parent(target, option)
    handle, name = tempfile.mkstemp(prefix=f".{target.stem}.partial-", suffix=target.suffix, dir=target.parent)
    os.close(handle)
    temp = Path(name)
    try:
        yield temp
        umask = os.umask(0)
        os.umask(umask)
        temp.chmod(0o666 & ~umask)
        os.replace(temp, target)
    except BaseException:
        temp.unlink(missing_ok=True)
        raise
