"""Atomic writes: a file appears complete or not at all, and no temporary file is ever
left behind, even when the writer fails half way."""

from __future__ import annotations

import os
import stat

import pytest
from matplotlib.figure import Figure

from rocketsim.atomic import atomic_create_text, atomic_open, atomic_write_bytes, atomic_write_text
from rocketsim.output.figure_file import save_figure


class Boom(RuntimeError):
    """The failure a test injects in the middle of a write."""


def test_text_and_bytes_land_whole_with_no_temp_left(tmp_path):
    atomic_write_text(tmp_path / "a.txt", "héllo\nworld\n")
    atomic_write_bytes(tmp_path / "b.bin", b"\x00\x01\x02")
    assert (tmp_path / "a.txt").read_text(encoding="utf-8") == "héllo\nworld\n"
    assert (tmp_path / "b.bin").read_bytes() == b"\x00\x01\x02"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.txt", "b.bin"]


def test_new_file_is_world_readable(tmp_path):
    # mkstemp makes 0600 files; an output file should be readable like any other.
    atomic_write_text(tmp_path / "a.txt", "x")
    assert stat.S_IMODE(os.stat(tmp_path / "a.txt").st_mode) == 0o644


def test_replacing_keeps_the_old_permissions(tmp_path):
    path = tmp_path / "a.txt"
    path.write_text("old")
    os.chmod(path, 0o600)
    atomic_write_text(path, "new")
    assert path.read_text() == "new"
    assert stat.S_IMODE(os.stat(path).st_mode) == 0o600


def test_failure_mid_write_keeps_the_previous_content(tmp_path):
    path = tmp_path / "table.csv"
    path.write_text("old complete content\n")
    with pytest.raises(Boom):
        with atomic_open(path, "w") as f:
            f.write("new, half")
            f.flush()
            raise Boom()
    assert path.read_text() == "old complete content\n"
    assert [p.name for p in tmp_path.iterdir()] == ["table.csv"]


def test_failure_mid_write_of_a_new_file_leaves_nothing(tmp_path):
    with pytest.raises(Boom):
        with atomic_open(tmp_path / "new.bin", "wb") as f:
            f.write(b"x" * 100_000)
            raise Boom()
    assert list(tmp_path.iterdir()) == []


def test_the_target_is_untouched_until_the_writer_finishes(tmp_path):
    path = tmp_path / "a.txt"
    path.write_text("old")
    with atomic_open(path, "w") as f:
        f.write("new")
        f.flush()
        assert path.read_text() == "old"  # the new bytes live in a temporary sibling
        assert len(list(tmp_path.iterdir())) == 2
    assert path.read_text() == "new"


def test_unknown_mode_is_refused(tmp_path):
    with pytest.raises(ValueError):
        with atomic_open(tmp_path / "a.txt", "a"):
            pass
    assert list(tmp_path.iterdir()) == []


def test_save_figure_writes_a_png(tmp_path):
    fig = Figure()
    fig.add_subplot().plot([0, 1], [0, 1])
    path = save_figure(fig, tmp_path / "f.png", dpi=50)
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert [p.name for p in tmp_path.iterdir()] == ["f.png"]


def test_save_figure_closes_a_pyplot_figure(tmp_path):
    # A figure pyplot made stays in pyplot's registry (and memory) until closed: save_figure
    # closes it. Figures rocketsim makes never enter pyplot and are freed with their last
    # reference, so they are not cleared (clearing re-creates every axes' ticks: time).
    import matplotlib.pyplot as plt

    fig = plt.figure()
    fig.add_subplot().plot([0, 1], [0, 1])
    number = fig.number
    save_figure(fig, tmp_path / "f.png", dpi=50)
    assert number not in plt.get_fignums()


def test_save_figure_that_fails_to_render_writes_nothing(tmp_path):
    fig = Figure()
    fig.add_subplot().plot([0, 1], [0, 1])
    with pytest.raises(ValueError):
        save_figure(fig, tmp_path / "f.png", fmt="not-a-format")
    assert list(tmp_path.iterdir()) == []


def test_create_writes_a_new_file_whole(tmp_path):
    atomic_create_text(tmp_path / "m.toml", "a = 1\n")
    assert (tmp_path / "m.toml").read_text(encoding="utf-8") == "a = 1\n"
    assert stat.S_IMODE((tmp_path / "m.toml").stat().st_mode) == 0o644
    assert [p.name for p in tmp_path.iterdir()] == ["m.toml"]


@pytest.mark.parametrize("hard_links", [True, False])
def test_create_never_writes_over_a_file(tmp_path, monkeypatch, hard_links):
    """Also where the file system has no hard links (the fallback checks, then renames)."""
    if not hard_links:
        def no_link(src, dst):
            raise PermissionError(1, "Operation not permitted")

        monkeypatch.setattr(os, "link", no_link)
    (tmp_path / "m.toml").write_text("mine\n", encoding="utf-8")
    with pytest.raises(FileExistsError):
        atomic_create_text(tmp_path / "m.toml", "theirs\n")
    assert (tmp_path / "m.toml").read_text(encoding="utf-8") == "mine\n"
    assert [p.name for p in tmp_path.iterdir()] == ["m.toml"]
    atomic_create_text(tmp_path / "new.toml", "b = 2\n")  # a new name still works
    assert (tmp_path / "new.toml").read_text(encoding="utf-8") == "b = 2\n"
