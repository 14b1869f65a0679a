"""How message values travel: float payloads as fp32, fp16 or int8 with a per-channel scale; integer payloads
(depth bins, When2com scores are floats) always as they are.

Each coding is a strategy object with a one-byte ``code`` on the wire. ``max_error(values)`` is the largest
absolute decode error the coding allows for those values: 0 (fp32), half an fp16 ulp at the largest magnitude
(fp16), half a quantisation step of each channel (int8).
"""

from __future__ import annotations

import abc
import math

import numpy as np

from bm2cp.errors import BM2CPError


class ValueEncodeError(BM2CPError):
    """The values cannot be represented by the chosen coding (non-finite, or beyond fp16's range)."""


class ValueDecodeError(BM2CPError):
    """A value block does not match its header (length, scales)."""


_FP16_MAX = float(np.finfo(np.float16).max)  # 65504 (IEEE 754 binary16)

# Wire codes of integer payloads, carried bit-exactly whatever float coding is chosen.
RAW_DTYPES: dict[int, np.dtype] = {
    16: np.dtype(np.int8), 17: np.dtype(np.int16), 18: np.dtype(np.int32), 19: np.dtype(np.int64),
    20: np.dtype(np.uint8), 21: np.dtype(np.bool_),
}
RAW_CODES = {dtype: code for code, dtype in RAW_DTYPES.items()}


class ValueCoding(abc.ABC):
    """A float payload's representation on the wire."""

    code: int
    name: str

    @abc.abstractmethod
    def encode(self, values: np.ndarray, *, channel_axis: int | None) -> bytes:
        """float32 values -> bytes (scales first where the coding has them)."""

    @abc.abstractmethod
    def decode(self, data: bytes, *, shape: tuple[int, ...], channel_axis: int | None) -> np.ndarray:
        """bytes -> float32 values of ``shape``."""

    @abc.abstractmethod
    def max_error(self, values: np.ndarray, *, channel_axis: int | None) -> np.ndarray:
        """Per-element bound of |decode(encode(v)) - v| (same shape as ``values``)."""


def _check_finite(values: np.ndarray) -> None:
    if not np.isfinite(values).all():
        raise ValueEncodeError("message values hold NaN or inf")


def _expect(data: bytes, n: int, what: str) -> None:
    if len(data) != n:
        raise ValueDecodeError(f"{what}: {len(data)} bytes, {n} expected")


class Float32Values(ValueCoding):
    code, name = 0, "fp32"

    def encode(self, values: np.ndarray, *, channel_axis: int | None) -> bytes:
        _check_finite(values)
        return np.ascontiguousarray(values, dtype="<f4").tobytes()

    def decode(self, data: bytes, *, shape: tuple[int, ...], channel_axis: int | None) -> np.ndarray:
        _expect(data, 4 * math.prod(shape), "fp32 values")
        return np.frombuffer(data, dtype="<f4").astype(np.float32).reshape(shape)

    def max_error(self, values: np.ndarray, *, channel_axis: int | None) -> np.ndarray:
        return np.zeros(values.shape, dtype=np.float64)


class Float16Values(ValueCoding):
    code, name = 1, "fp16"

    def encode(self, values: np.ndarray, *, channel_axis: int | None) -> bytes:
        _check_finite(values)
        if values.size and float(np.abs(values).max()) > _FP16_MAX:
            raise ValueEncodeError(f"a value beyond fp16's range ({_FP16_MAX:g}); use fp32")
        return np.ascontiguousarray(values, dtype="<f2").tobytes()

    def decode(self, data: bytes, *, shape: tuple[int, ...], channel_axis: int | None) -> np.ndarray:
        _expect(data, 2 * math.prod(shape), "fp16 values")
        return np.frombuffer(data, dtype="<f2").astype(np.float32).reshape(shape)

    def max_error(self, values: np.ndarray, *, channel_axis: int | None) -> np.ndarray:
        # round-to-nearest: half the spacing at each value, at least half the smallest subnormal step
        return np.maximum(np.spacing(np.abs(values).astype(np.float16)).astype(np.float64) / 2, 2.0 ** -25)


class Int8Values(ValueCoding):
    """Symmetric int8 per channel: ``q = round(v / s_c)``, ``s_c = max |v_c| / 127`` (1 where a channel is all
    zero), so exact zeros stay exact zeros (quantisation adds no non-zero to a post-ReLU map). Scales travel as float32."""

    code, name = 2, "int8"

    @staticmethod
    def _scales(values: np.ndarray, channel_axis: int | None) -> np.ndarray:
        if channel_axis is None or values.ndim == 0:
            peak = np.abs(values).max(initial=0.0).reshape(1)
        else:
            axes = tuple(a for a in range(values.ndim) if a != channel_axis)
            peak = np.abs(values).max(axis=axes, initial=0.0).reshape(-1)
        return np.where(peak > 0, peak / 127.0, 1.0).astype(np.float32)

    @staticmethod
    def _broadcast(scales: np.ndarray, ndim: int, channel_axis: int | None) -> np.ndarray:
        if channel_axis is None:
            return scales.reshape((1,) * ndim) if ndim else scales.reshape(())
        shape = [1] * ndim
        shape[channel_axis] = -1
        return scales.reshape(shape)

    def encode(self, values: np.ndarray, *, channel_axis: int | None) -> bytes:
        _check_finite(values)
        scales = self._scales(values, channel_axis)
        q = np.clip(np.rint(values / self._broadcast(scales, values.ndim, channel_axis)), -127, 127).astype(np.int8)
        return scales.astype("<f4").tobytes() + q.tobytes()

    def decode(self, data: bytes, *, shape: tuple[int, ...], channel_axis: int | None) -> np.ndarray:
        channels = 1 if channel_axis is None or not shape else shape[channel_axis]
        _expect(data, 4 * channels + math.prod(shape), "int8 values with scales")
        scales = np.frombuffer(data[: 4 * channels], dtype="<f4").astype(np.float32)
        if not (np.isfinite(scales).all() and (scales > 0).all()):
            raise ValueDecodeError("int8 scales must be finite and positive")
        q = np.frombuffer(data[4 * channels:], dtype=np.int8).reshape(shape)
        return (q.astype(np.float32) * self._broadcast(scales, len(shape), channel_axis)).astype(np.float32)

    def max_error(self, values: np.ndarray, *, channel_axis: int | None) -> np.ndarray:
        s = self._broadcast(self._scales(values, channel_axis), values.ndim, channel_axis).astype(np.float64)
        return np.broadcast_to(s / 2 * (1 + 1e-6), values.shape)


FLOAT_CODINGS: dict[int, ValueCoding] = {c.code: c for c in (Float32Values(), Float16Values(), Int8Values())}
CODINGS_BY_NAME: dict[str, ValueCoding] = {c.name: c for c in FLOAT_CODINGS.values()}
