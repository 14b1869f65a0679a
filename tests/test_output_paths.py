"""The output / input collision check shared by ``train``, ``eval`` and ``replay`` (issue 30): resolved paths,
links followed, folders stand for their contents, one line naming both paths."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from bm2cp.errors import ConfigError
from bm2cp.output_paths import PathRole, check_no_clash


def _clash(inputs, outputs) -> str:
    with pytest.raises(ConfigError) as info:
        check_no_clash(inputs=inputs, outputs=outputs)
    message = str(info.value)
    assert "\n" not in message
    return message


def test_same_file_direct_through_a_symlink_and_through_a_hard_link(tmp_path: Path) -> None:
    key = tmp_path / "fleet.key"
    key.write_bytes(b"k" * 32)
    message = _clash([PathRole("--key-file", key)], [PathRole("--out", key)])
    assert f"--out {key}" in message and f"--key-file {key}" in message
    link = tmp_path / "link.yaml"
    link.symlink_to(key)
    assert "(-> " in _clash([PathRole("--key-file", key)], [PathRole("--out", link)])
    linked_dir = tmp_path / "d"
    linked_dir.symlink_to(tmp_path)
    _clash([PathRole("--key-file", key)], [PathRole("--out", linked_dir / "fleet.key")])  # a link above it
    hard = tmp_path / "hard.yaml"
    os.link(key, hard)
    _clash([PathRole("--key-file", key)], [PathRole("--out", hard)])
    assert key.read_bytes() == b"k" * 32


def test_outputs_clash_with_each_other_also_before_they_exist(tmp_path: Path) -> None:
    log = tmp_path / "r.frames.jsonl"
    dangling = tmp_path / "r.yaml"
    dangling.symlink_to(log)  # the result path is a link to where the log will be written
    message = _clash([], [PathRole("--log", log), PathRole("--out", dangling)])
    assert "--out" in message and "--log" in message
    assert not log.exists()


def test_folders_stand_for_what_they_hold(tmp_path: Path) -> None:
    data = tmp_path / "data"
    (data / "train").mkdir(parents=True)
    assert "lies inside" in _clash([PathRole("data.root", data, folder=True)],
                                   [PathRole("--out", data / "train" / "r.yaml")])
    viz = tmp_path / "viz"
    assert "holds" in _clash([PathRole("--key-file", viz / "k.key")], [PathRole("--viz folder", viz, folder=True)])
    assert "lies inside" in _clash([], [PathRole("--viz folder", viz, folder=True),
                                        PathRole("--save-predictions", viz / "p.npz")])


def test_neighbours_and_name_prefixes_are_no_clash(tmp_path: Path) -> None:
    data = tmp_path / "data"
    data.mkdir()
    check_no_clash(inputs=[PathRole("data.root", data, folder=True), PathRole("the checkpoint", tmp_path / "w"),
                           PathRole("--key-file", None)],
                   outputs=[PathRole("--out", tmp_path / "data2" / "r.yaml"), PathRole("--log", tmp_path / "w.log"),
                            PathRole("--save-predictions", None), PathRole("--viz folder", tmp_path / "r_viz",
                                                                           folder=True)])
    # two inputs may share a path (nothing writes them)
    check_no_clash(inputs=[PathRole("a", data, folder=True), PathRole("b", data)], outputs=[])
