"""The one safe-open helper (``bm2cp.data.io.files.open_regular``) and the readers that go through it.

A FIFO, a device, a folder or a socket where a file is read is refused at once (never a blocked read), a file
larger than its kind may be is refused before a byte is read, and image / point counts are bounded from their
headers before decoding; every refusal is one error naming the file.
"""

from __future__ import annotations

import io
import os
import signal
import socket
import struct
import zlib
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from bm2cp.data.io import read_image, read_json, read_pcd, read_yaml, write_pcd
from bm2cp.data.io.files import MAX_BYTES, check_regular, open_regular, read_regular
from bm2cp.errors import BM2CPError, CheckpointError, ConfigError, DataFormatError


@pytest.fixture(autouse=True)
def _no_hang():
    """A regression (a blocking open of a FIFO) fails the test instead of hanging the suite."""
    def hung(signum, frame):
        raise TimeoutError("a reader blocked")

    old = signal.signal(signal.SIGALRM, hung)
    signal.alarm(10)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)


def _fifo(path: Path) -> Path:
    os.mkfifo(path)
    return path


def _sparse(path: Path, size: int) -> Path:
    with open(path, "wb") as fh:
        fh.truncate(size)
    return path


def _one_line(exc: BaseException, *needles: str) -> None:
    text = str(exc)
    assert "\n" not in text, text
    for needle in needles:
        assert needle in text, (needle, text)


# ------------------------------------------------------------------------------------------------ the helper
def test_special_files_are_refused_naming_the_file_and_what_it_is(tmp_path):
    fifo = _fifo(tmp_path / "pipe")
    with pytest.raises(DataFormatError) as info:
        read_regular(fifo, "yaml")
    _one_line(info.value, str(fifo), "FIFO")
    with pytest.raises(DataFormatError) as info:
        read_regular("/dev/zero", "key")
    _one_line(info.value, "/dev/zero", "character device")
    with pytest.raises(DataFormatError) as info:
        read_regular(tmp_path, "pcd")
    _one_line(info.value, str(tmp_path), "a folder")
    sock = socket.socket(socket.AF_UNIX)
    try:
        sock.bind(str(tmp_path / "s"))
        with pytest.raises(DataFormatError, match="a socket"):
            read_regular(tmp_path / "s", "json")
    finally:
        sock.close()


def test_size_is_checked_before_reading(tmp_path):
    big = _sparse(tmp_path / "big.pcd", MAX_BYTES["pcd"] + 1)
    with pytest.raises(DataFormatError) as info:
        read_regular(big, "pcd")
    _one_line(info.value, str(big), f"{MAX_BYTES['pcd'] + 1} bytes", "pcd file")
    small = tmp_path / "small"
    small.write_bytes(b"12345")
    assert read_regular(small, "key") == b"12345"
    with pytest.raises(DataFormatError, match="more than the 4"):
        read_regular(small, "key", max_bytes=4)
    check_regular(small, "key")


@pytest.mark.parametrize("make, problem", [
    (lambda d: d / "missing", "file not found"),
    (lambda d: d / ("x" * 300), "file name too long"),
])
def test_os_errors_of_the_open_are_one_line(tmp_path, make, problem):
    with pytest.raises(DataFormatError) as info:
        open_regular(make(tmp_path), "data")
    _one_line(info.value, problem)


def test_a_symlink_loop_and_an_unreadable_file(tmp_path):
    (tmp_path / "a").symlink_to(tmp_path / "b")
    (tmp_path / "b").symlink_to(tmp_path / "a")
    with pytest.raises(DataFormatError) as info:
        read_regular(tmp_path / "a", "yaml")
    _one_line(info.value, "loop of symbolic links")
    locked = tmp_path / "locked.yaml"
    locked.write_text("a: 1\n")
    locked.chmod(0)
    try:
        if os.access(locked, os.R_OK):
            pytest.skip("running as root: permissions do not apply")
        with pytest.raises(DataFormatError) as info:
            read_yaml(locked)
        _one_line(info.value, str(locked), "permission denied")
    finally:
        locked.chmod(0o644)


# ----------------------------------------------------------------------------------------------- the readers
def test_dataset_readers_refuse_a_fifo_and_a_folder(tmp_path):
    for reader, name in ((read_yaml, "f.yaml"), (read_json, "f.json"), (read_pcd, "f.pcd"), (read_image, "f.png")):
        with pytest.raises(DataFormatError, match="FIFO"):
            reader(_fifo(tmp_path / name))
        (tmp_path / "dir").mkdir(exist_ok=True)
        with pytest.raises(DataFormatError, match="a folder"):
            reader(tmp_path / "dir")


def test_a_sparse_multi_gigabyte_pcd_is_refused_before_reading(tmp_path):
    path = _sparse(tmp_path / "huge.pcd", 4 << 30)
    with pytest.raises(DataFormatError) as info:
        read_pcd(path)
    _one_line(info.value, str(path), "bytes, more than")


def test_a_pcd_header_declaring_too_many_points_is_refused(tmp_path):
    write_pcd(tmp_path / "ok.pcd", np.zeros((3, 4), np.float32), encoding="binary")
    raw = (tmp_path / "ok.pcd").read_bytes().replace(b"WIDTH 3", b"WIDTH 100000000").replace(b"POINTS 3",
                                                                                          b"POINTS 100000000")
    (tmp_path / "lie.pcd").write_bytes(raw)
    with pytest.raises(DataFormatError, match="100000000 POINTS, more than"):
        read_pcd(tmp_path / "lie.pcd")


def _claim_size(data: bytes, fmt: str, w: int, h: int) -> bytes:
    if fmt == "PNG":  # IHDR is the first chunk: length, type, width, height, ..., CRC over type + data
        ihdr = bytearray(data[8:8 + 8 + 13 + 4])
        ihdr[8:16] = struct.pack(">II", w, h)
        ihdr[21:25] = struct.pack(">I", zlib.crc32(bytes(ihdr[4:21])) & 0xFFFFFFFF)
        return data[:8] + bytes(ihdr) + data[8 + 25:]
    at = data.index(b"\xff\xc0")  # baseline SOF0: marker, length, precision, height, width
    return data[:at + 5] + struct.pack(">HH", h, w) + data[at + 9:]


@pytest.mark.filterwarnings("ignore::PIL.Image.DecompressionBombWarning")
@pytest.mark.parametrize("fmt, suffix", [("PNG", ".png"), ("JPEG", ".jpg")])
def test_an_image_header_claiming_12000_x_12000_is_refused_before_decoding(tmp_path, fmt, suffix):
    buf = io.BytesIO()
    Image.fromarray(np.zeros((8, 8, 3), np.uint8)).save(buf, format=fmt)
    path = tmp_path / f"bomb{suffix}"
    path.write_bytes(_claim_size(buf.getvalue(), fmt, 12000, 12000))
    with Image.open(path) as img:
        assert img.size == (12000, 12000)  # the forged header is what PIL reads
    with pytest.raises(DataFormatError) as info:
        read_image(path)
    _one_line(info.value, str(path), "12000 x 12000")


def test_config_and_its_base_as_fifo_are_refused(tmp_path):
    from bm2cp.config import read_config_file

    with pytest.raises(ConfigError) as info:
        read_config_file(_fifo(tmp_path / "exp.yaml"))
    _one_line(info.value, "exp.yaml", "FIFO")
    _fifo(tmp_path / "base.yaml")
    (tmp_path / "leaf.yaml").write_text("base: base.yaml\n")
    with pytest.raises(ConfigError, match=r"base\.yaml: cannot read config \(is a FIFO"):
        read_config_file(tmp_path / "leaf.yaml")
    _sparse(tmp_path / "huge.yaml", 3 << 30)
    with pytest.raises(ConfigError, match="bytes, more than"):
        read_config_file(tmp_path / "huge.yaml")


@pytest.mark.parametrize("make", [
    lambda d: _fifo(d / "key"), lambda d: Path("/dev/zero"), lambda d: _sparse(d / "key", 3 << 30),
    lambda d: d,
])
def test_key_file_special_or_huge_is_a_one_line_config_error(tmp_path, make):
    from bm2cp.runtime.session import _key

    with pytest.raises(ConfigError) as info:
        _key(make(tmp_path))
    _one_line(info.value, "--key-file")


def test_weights_and_predictions_as_fifo_are_refused(tmp_path):
    from bm2cp.engine.checkpoint import read_model_metadata, read_training_state
    from bm2cp.eval.predictions import load_predictions

    with pytest.raises(CheckpointError, match="FIFO"):
        read_model_metadata(_fifo(tmp_path / "model.safetensors"))
    (tmp_path / "step").mkdir()
    _fifo(tmp_path / "step" / "state.safetensors")
    with pytest.raises(CheckpointError, match="FIFO"):
        read_training_state(tmp_path / "step")
    with pytest.raises(DataFormatError, match="FIFO"):
        load_predictions(_fifo(tmp_path / "p.npz"))
    with pytest.raises(BM2CPError, match="a folder"):
        load_predictions(tmp_path)
