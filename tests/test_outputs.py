"""The one output rule (saf3r_adapters.running.outputs) and every writing command under it: nothing saf3r did not write is
deleted, inputs are never written over, missing parents are created, a failure leaves the target as it was."""
import json
from pathlib import Path

import pytest

from saf3r_adapters import Saf3rError
from saf3r_adapters.cli import main
from saf3r_adapters.running.outputs import MANIFEST, output_file, output_folder
from saf3r_adapters.core.profile import Profile
from saf3r_kernels import Dense, Stride
import shared_data



def tree(folder: Path) -> dict[str, str]:
    return {str(p.relative_to(folder)): (p.read_bytes().decode("latin-1") if p.is_file() else "/")
            for p in sorted(folder.rglob("*"))}


def write_run(out, files, overwrite=False, inputs=()):
    with output_folder(out, overwrite, inputs) as stage:
        for name, text in files.items():
            (stage / name).write_text(text)


# ---- folders -------------------------------------------------------------------------------------------------------
def test_new_folder_and_missing_parents_are_created(tmp_path):
    out = tmp_path / "a" / "b" / "out"
    write_run(out, {"x.txt": "1"})
    assert sorted(p.name for p in out.iterdir()) == [MANIFEST, "x.txt"]
    assert json.loads((out / MANIFEST).read_text()) == {"written": ["x.txt"]}
    assert sorted(p.name for p in out.parent.iterdir()) == ["out"]  # no stage left beside it


def test_non_empty_folder_is_refused_without_overwrite(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "mine.txt").write_text("mine")
    with pytest.raises(Saf3rError, match="not empty.*--overwrite"):
        write_run(out, {"x.txt": "1"})
    assert tree(out) == {"mine.txt": "mine"}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_overwrite_replaces_only_what_saf3r_wrote(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "mine.txt").write_text("mine")
    (out / "notes").mkdir()
    (out / "notes" / "n.md").write_text("n")
    write_run(out, {"a.txt": "1", "b.txt": "1"}, overwrite=True)
    write_run(out, {"a.txt": "2"}, overwrite=True)  # b.txt was saf3r's: it goes; mine.txt and notes/ stay
    assert tree(out) == {MANIFEST: json.dumps({"written": ["a.txt"]}, indent=1), "a.txt": "2", "mine.txt": "mine",
                         "notes": "/", "notes/n.md": "n"}


def test_overwrite_refuses_a_name_saf3r_did_not_write(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "points.ply").write_text("the user's own")
    with pytest.raises(Saf3rError, match="points.ply, which saf3r did not write"):
        write_run(out, {"points.ply": "ours"}, overwrite=True)
    assert tree(out) == {"points.ply": "the user's own"}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_a_manifest_cannot_reach_outside_its_folder(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (tmp_path / "precious").write_text("p")
    (out / MANIFEST).write_text(json.dumps({"written": ["../precious", "/etc", ".."]}))
    write_run(out, {"a.txt": "1"}, overwrite=True)
    assert (tmp_path / "precious").read_text() == "p"


@pytest.mark.parametrize("where", ["same", "inside", "deep"])
def test_a_folder_holding_the_inputs_is_refused_even_with_overwrite(tmp_path, where):
    images = tmp_path / "photos"
    (images / "sub").mkdir(parents=True)
    inputs = [images / "sub" / "0.jpg"] if where == "deep" else [images / "0.jpg"]
    inputs[0].write_text("photo")
    out = {"same": images, "inside": images, "deep": tmp_path}[where]
    before = tree(tmp_path)
    with pytest.raises(Saf3rError, match="input"):
        write_run(out, {"a.txt": "1"}, overwrite=True, inputs=inputs)
    assert tree(tmp_path) == before


def test_an_error_or_interrupt_leaves_the_folder_as_it_was(tmp_path):
    out = tmp_path / "out"
    write_run(out, {"a.txt": "1"})
    before = tree(out)
    for exc in (RuntimeError("boom"), KeyboardInterrupt()):
        with pytest.raises(type(exc)):
            with output_folder(out, True) as stage:
                (stage / "a.txt").write_text("2")
                raise exc
        assert tree(out) == before
        assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_a_file_is_not_a_folder_target(tmp_path):
    (tmp_path / "f").write_text("x")
    with pytest.raises(Saf3rError, match="not a folder"):
        write_run(tmp_path / "f", {}, overwrite=True)


# ---- files ---------------------------------------------------------------------------------------------------------
def test_file_rule(tmp_path):
    target = tmp_path / "deep" / "er" / "p.yaml"
    with output_file(target) as temp:
        assert temp.suffix == ".yaml" and temp.parent == target.parent
        temp.write_text("1")
    assert target.read_text() == "1"
    with pytest.raises(Saf3rError, match="file exists.*--overwrite"):
        with output_file(target):
            pass
    with pytest.raises(RuntimeError):
        with output_file(target, overwrite=True) as temp:
            temp.write_text("2")
            raise RuntimeError
    assert target.read_text() == "1" and sorted(p.name for p in target.parent.iterdir()) == ["p.yaml"]
    with output_file(target, overwrite=True) as temp:
        temp.write_text("3")
    assert target.read_text() == "3"
    with pytest.raises(Saf3rError, match="is a folder"):
        with output_file(tmp_path / "deep", overwrite=True):
            pass
    with pytest.raises(Saf3rError, match="is the input"):
        with output_file(target, overwrite=True, inputs=[target]):
            pass
    assert target.read_text() == "3"


def test_a_parent_that_is_a_file_is_one_clear_error(tmp_path):
    (tmp_path / "f").write_text("x")
    with pytest.raises(Saf3rError, match="cannot create its parent folder"):
        with output_file(tmp_path / "f" / "p.yaml"):
            pass


# ---- the commands --------------------------------------------------------------------------------------------------
def run_cli(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


@pytest.fixture
def photos(tmp_path):
    pytest.importorskip("depth_anything_3", reason="DA3-small runs need: pip install depth-anything-3 --no-deps")
    return shared_data.kitchen_photos(tmp_path / "ow2", 2)


RUN = ["run", "--model", "da3-small", "--weights", "random", "--process-res", "70", "--device", "cpu", "--quiet"]


def test_run_never_deletes_its_inputs(photos, tmp_path, capsys):
    """The reported case: ``saf3r run --images ow2 --out ow2 --overwrite`` deleted the photos."""
    before = tree(tmp_path)
    for out in (photos, tmp_path):
        code, _, err = run_cli(capsys, *RUN, "--images", photos, "--out", out, "--overwrite")
        assert code == 2 and len(err.strip().splitlines()) == 1 and "input" in err, err
        assert tree(tmp_path) == before


def test_run_overwrite_keeps_the_users_files(photos, tmp_path, capsys):
    out = tmp_path / "recon"
    out.mkdir()
    (out / "notes.txt").write_text("mine")
    assert run_cli(capsys, *RUN, "--images", photos, "--out", out, "--overwrite")[0] == 0
    first = set(p.name for p in out.iterdir())
    assert {"notes.txt", "summary.json", "points.ply", MANIFEST} <= first
    assert run_cli(capsys, *RUN, "--images", photos, "--out", out, "--overwrite")[0] == 0
    assert set(p.name for p in out.iterdir()) == first and (out / "notes.txt").read_text() == "mine"


def write_profile(path):
    Profile(adapter="toy", model="toy", num_heads=2, layers=[[Dense(), Stride(stride=2)]]).save(path)
    return path


def test_inspect_png_creates_parents_and_follows_the_file_rule(tmp_path, capsys):
    pytest.importorskip("matplotlib")
    prof = write_profile(tmp_path / "p.yaml")
    png = tmp_path / "missing" / "dir" / "h.png"
    code, out, err = run_cli(capsys, "inspect", prof, "--png", png)
    assert code == 0 and png.read_bytes().startswith(b"\x89PNG"), err
    code, _, err = run_cli(capsys, "inspect", prof, "--png", png)
    assert code == 2 and "file exists" in err and len(err.strip().splitlines()) == 1
    assert run_cli(capsys, "inspect", prof, "--png", png, "--overwrite")[0] == 0
    code, _, err = run_cli(capsys, "inspect", prof, "--png", prof, "--overwrite")
    assert code == 2 and "is the input" in err and prof.read_text().startswith("saf3r_profile")


def test_profile_and_eval_refuse_an_existing_out_before_any_work(tmp_path, capsys):
    existing = tmp_path / "x.yaml"
    existing.write_text("keep")
    code, _, err = run_cli(capsys, "profile", "--model", "no-such-model", "--calib", tmp_path, "--out", existing)
    assert code == 2 and "file exists" in err and existing.read_text() == "keep"
    code, _, err = run_cli(capsys, "eval", "--model", "no-such-model", "--dataset", "eth3d", "--root", tmp_path,
                           "--out", existing)
    assert code == 2 and "file exists" in err and existing.read_text() == "keep"
