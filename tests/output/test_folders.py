"""Output-folder rules (docs/outputs.md, "Output folders"; rocketsim.output.folders), as library calls.

Each rule of the module docstring is one test: a command replaces its own results and
removes its own stale files; another command's or another mission's results, or unmarked
rocketsim results, are refused unless ``force``; ``force`` takes the folder over (the old
owner's files removed, the user's own files never); the lock refuses a second claim while
the first is held; a broken marker is refused; Monte Carlo work is protected.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from rocketsim.errors import InputError
from rocketsim.output.folders import (
    LOCK_NAME,
    MARKER_NAME,
    check_file_output,
    claim_folder,
    file_sha256,
    monte_refusal,
    read_marker,
)


@pytest.fixture()
def missions(tmp_path: Path) -> tuple[Path, Path]:
    a, b = tmp_path / "a.toml", tmp_path / "b.toml"
    a.write_text("# a\n")
    b.write_text("# b\n")
    return a, b


def _write(folder: Path, *names: str) -> list[Path]:
    paths = []
    for name in names:
        (folder / name).write_text(name)
        paths.append(folder / name)
    return paths


def _visible(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if not p.name.startswith("."))


def test_marker_records_owner_mission_and_files(tmp_path: Path, missions) -> None:
    out = tmp_path / "out" / "deep"  # parents created
    with claim_folder(out, "fly", missions[0]) as folder:
        folder.record(_write(out, "ascent.csv", "summary.json"))
    marker = read_marker(out)
    assert marker.command == "fly" and marker.complete
    assert marker.mission_file == str(missions[0].resolve())
    assert marker.mission_sha256 == file_sha256(missions[0])
    assert marker.files == ("ascent.csv", "summary.json")
    raw = json.loads((out / MARKER_NAME).read_text())
    assert raw["time"].endswith("+00:00") and raw["rocketsim_version"]


def test_sha256_is_of_the_file_bytes(tmp_path: Path) -> None:
    import hashlib

    path = tmp_path / "m.toml"
    path.write_bytes(b"abc")
    # FIPS 180-2, appendix B.1: SHA-256("abc")
    assert file_sha256(path) == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
    assert file_sha256(path) == hashlib.sha256(b"abc").hexdigest()


def test_own_results_replaced_and_stale_files_removed(tmp_path: Path, missions) -> None:
    with claim_folder(tmp_path, "fly", missions[0]) as folder:
        folder.record(_write(tmp_path, "ascent_combined.csv", "ascent_upper.csv", "summary.json"))
    (tmp_path / "notes.txt").write_text("mine")  # the user's own file: never listed, never touched
    with claim_folder(tmp_path, "fly", missions[0]) as folder:
        assert folder.previous.files == ("ascent_combined.csv", "ascent_upper.csv", "summary.json")
        folder.record(_write(tmp_path, "ascent.csv", "summary.json"))
    assert _visible(tmp_path) == ["a.toml", "ascent.csv", "b.toml", "notes.txt", "summary.json"]
    assert read_marker(tmp_path).files == ("ascent.csv", "summary.json")


def test_another_command_is_refused_naming_force(tmp_path: Path, missions) -> None:
    with claim_folder(tmp_path, "monte", missions[0]) as folder:
        folder.record(_write(tmp_path, "runs.csv", "summary.json"))
    with pytest.raises(InputError) as info:
        claim_folder(tmp_path, "fly", missions[0])
    (problem,) = info.value.problems
    assert problem.source == str(tmp_path) and "`rocketsim monte`" in problem.message and "--force" in problem.message
    assert (tmp_path / "runs.csv").read_text() == "runs.csv"  # untouched


def test_another_mission_is_refused(tmp_path: Path, missions) -> None:
    with claim_folder(tmp_path, "fly", missions[0]) as folder:
        folder.record(_write(tmp_path, "summary.json"))
    with pytest.raises(InputError, match="another mission"):
        claim_folder(tmp_path, "fly", missions[1])
    # An edited mission (same file, new text) is still the same mission: replaced.
    missions[0].write_text("# a, edited\n")
    with claim_folder(tmp_path, "fly", missions[0]) as folder:
        folder.record(_write(tmp_path, "summary.json"))
    assert read_marker(tmp_path).mission_sha256 == file_sha256(missions[0])


def test_unmarked_results_are_refused_but_other_files_are_fine(tmp_path: Path, missions) -> None:
    (tmp_path / "photo.jpg").write_text("x")
    with claim_folder(tmp_path, "fly", missions[0]) as folder:  # nothing of ours here: fine
        folder.record([])
    other = tmp_path / "old"
    other.mkdir()
    _write(other, "summary.json", "trajectory.png")  # results from before markers existed
    with pytest.raises(InputError, match=r"holds rocketsim results \(summary.json, trajectory.png\) with no record"):
        claim_folder(other, "fly", missions[0])


def test_force_takes_over_and_removes_only_the_old_owners_files(tmp_path: Path, missions) -> None:
    with claim_folder(tmp_path, "monte", missions[1]) as folder:
        folder.record(_write(tmp_path, "runs.csv", "landing.png", "summary.json"))
    (tmp_path / "notes.txt").write_text("mine")
    with claim_folder(tmp_path, "fly", missions[0], force=True) as folder:
        # Ownership changes at once: a run stopped here leaves a folder that says so.
        assert read_marker(tmp_path).command == "fly" and not read_marker(tmp_path).complete
        folder.record(_write(tmp_path, "ascent.csv", "summary.json"))
    assert _visible(tmp_path) == ["a.toml", "ascent.csv", "b.toml", "notes.txt", "summary.json"]


def test_results_the_user_deleted_protect_nothing(tmp_path: Path, missions) -> None:
    with claim_folder(tmp_path, "monte", missions[0]) as folder:
        folder.record(_write(tmp_path, "runs.csv"))
    (tmp_path / "runs.csv").unlink()
    with claim_folder(tmp_path, "fly", missions[0]) as folder:
        folder.record(_write(tmp_path, "summary.json"))
    assert read_marker(tmp_path).command == "fly"


def test_a_held_folder_refuses_a_second_claim(tmp_path: Path, missions) -> None:
    with claim_folder(tmp_path, "fly", missions[0]):
        for force in (False, True):  # --force never breaks a lock
            with pytest.raises(InputError, match=r"in use by another rocketsim run \(rocketsim fly, pid \d+\)"):
                claim_folder(tmp_path, "fly", missions[0], force=force)
    with claim_folder(tmp_path, "fly", missions[0]):  # released on exit
        pass
    assert (tmp_path / LOCK_NAME).exists()


def test_a_broken_marker_is_refused_unless_forced(tmp_path: Path, missions) -> None:
    (tmp_path / MARKER_NAME).write_text("{not json")
    with pytest.raises(InputError, match="not the marker rocketsim writes"):
        claim_folder(tmp_path, "fly", missions[0])
    with claim_folder(tmp_path, "fly", missions[0], force=True) as folder:
        folder.record([])
    assert read_marker(tmp_path).command == "fly"


def test_a_marker_never_makes_us_delete_outside_the_folder(tmp_path: Path, missions) -> None:
    victim = tmp_path / "victim.txt"
    victim.write_text("keep")
    out = tmp_path / "out"
    out.mkdir()
    (out / MARKER_NAME).write_text(json.dumps({"command": "fly", "mission_file": str(missions[0].resolve()),
                                                "files": ["../victim.txt", "/etc/hostname", "summary.json"]}))
    _write(out, "summary.json")
    with claim_folder(out, "fly", missions[0]) as folder:
        folder.record([])
    assert victim.read_text() == "keep" and not (out / "summary.json").exists()


def test_unwritable_paths_are_input_errors_naming_the_path(tmp_path: Path, missions, monkeypatch) -> None:
    a_file = tmp_path / "file.txt"
    a_file.write_text("x")
    with pytest.raises(InputError, match="is a file, not a folder") as info:
        claim_folder(a_file, "fly", missions[0])
    assert info.value.problems[0].source == str(a_file)
    with pytest.raises(InputError, match="cannot create the output folder"):
        claim_folder(a_file / "sub", "fly", missions[0])
    import errno
    import os

    def full(fd, *args):  # a disk that accepts no more data
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(os, "write", full)  # the probe's write
    monkeypatch.setattr(os, "fsync", full)  # and any forced write (the marker's)
    with pytest.raises(InputError, match="No space left on device") as info:
        claim_folder(tmp_path / "full", "fly", missions[0])
    assert info.value.problems[0].source == str(tmp_path / "full")
    with pytest.raises(InputError, match="No space left"):
        check_file_output(tmp_path / "full2" / "table.csv")


def test_monte_work_is_protected(tmp_path: Path, missions) -> None:
    runs = tmp_path / "runs.csv"
    with claim_folder(tmp_path, "monte", missions[0]) as folder:
        runs.write_text("index\n")
        folder.record([runs], details={"runs": 2000, "finished": 2000, "seed": 1})
    previous = read_marker(tmp_path)
    assert "finished Monte Carlo of 2,000 runs" in monte_refusal(previous, runs, 50, resume=False)
    assert "would keep only the first 100" in monte_refusal(previous, runs, 100, resume=True)
    assert monte_refusal(previous, runs, 2000, resume=True) is None  # nothing lost
    assert monte_refusal(previous, runs, 3000, resume=True) is None  # adds runs
    with claim_folder(tmp_path, "monte", missions[0]) as folder:
        folder.record([runs], complete=False, remove_stale=False, details={"runs": 2000, "finished": 783, "seed": 1})
    stopped = read_marker(tmp_path)
    assert "interrupted Monte Carlo (783 of 2,000 runs finished)" in monte_refusal(stopped, runs, 2000, resume=False)
    assert monte_refusal(stopped, runs, 2000, resume=True) is None
    runs.unlink()
    assert monte_refusal(stopped, runs, 10, resume=False) is None  # nothing left to protect
