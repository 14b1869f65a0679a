"""The payload schema of every message kind: what a decoded message's values, indices and dense shape must look
like for the receiver's fusion code to use it (:class:`bm2cp.models.comm.message.Message` documents each
kind; the producers are :mod:`bm2cp.models.comm.message` (bev), :mod:`bm2cp.models.comm.exchange` (points,
boxes), :mod:`bm2cp.models.depth.cooperative` (depth), :mod:`bm2cp.models.robust.corrected` (pose) and
:mod:`bm2cp.models.comm.when2com` (request, match)).

A well-formed frame (valid CRC, valid tag, consistent lengths) can still carry a payload that does not fit its
kind, e.g. boxes of shape (3, 2) or points of shape (5, 3): the fusion code would index columns that are not
there or read other numbers as box sizes. :func:`payload_problem` says what does not fit, and
:class:`bm2cp.runtime.gate.Gate` drops such a frame as ``schema``.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from bm2cp.models.comm.message import Message


@dataclass(frozen=True)
class PayloadSchema:
    """What one kind's payload must be.

    Attributes:
        dense_ndim: the values' number of dimensions when the message is dense (None: it cannot be dense).
        sparse_ndim: the values' number of dimensions when it is sparse (None: it cannot be sparse).
        columns: the size of the values' last dimension, when fixed (boxes: 8).
        length: the size of a 1-D dense payload, when fixed (match: 1).
        shape_ndim: the dense shape's number of dimensions of a sparse message.
        floating: values must be floating point (every kind but depth, whose bins may be integers).
        non_empty: the payload holds at least one value (a request without a query means nothing).
    """

    dense_ndim: int | None
    sparse_ndim: int | None = None
    columns: int | None = None
    length: int | None = None
    shape_ndim: int = 3
    floating: bool = True
    non_empty: bool = False

    def describe(self) -> str:
        forms = []
        if self.dense_ndim is not None:
            forms.append(f"dense {self.dense_ndim}-D")
        if self.sparse_ndim is not None:
            forms.append(f"sparse {self.sparse_ndim}-D with a {self.shape_ndim}-D dense shape")
        extra = f", last dimension {self.columns}" if self.columns is not None else ""
        extra += f", {self.length} value(s)" if self.length is not None else ""
        return " or ".join(forms) + extra


#: Every kind the codec carries (:data:`bm2cp.runtime.codec.KIND_CODES`) has a schema.
PAYLOAD_SCHEMAS: dict[str, PayloadSchema] = {
    "bev": PayloadSchema(dense_ndim=3, sparse_ndim=2),  # dense (C, ny, nx), sparse (K, C) into (C, ny, nx)
    "points": PayloadSchema(dense_ndim=2, columns=4),  # (N, 4) x, y, z, intensity
    "boxes": PayloadSchema(dense_ndim=2, columns=8),  # (K, 8) x, y, z, l, w, h, yaw, score
    "depth": PayloadSchema(dense_ndim=None, sparse_ndim=1, floating=False),  # (K,) bins into (n_cam, h, w)
    "pose": PayloadSchema(dense_ndim=2, columns=6),  # (K, 6) x, y, yaw, var_x, var_y, var_yaw
    "request": PayloadSchema(dense_ndim=1, non_empty=True),  # (Q,) the requester's query
    "match": PayloadSchema(dense_ndim=1, length=1),  # (1,) the matching score
}


def payload_problem(message: Message) -> str | None:
    """None when ``message``'s payload fits the schema of its kind, else one line saying what does not."""
    schema = PAYLOAD_SCHEMAS.get(message.kind)
    if schema is None:
        return f"no payload schema for kind {message.kind!r}"
    values = message.values
    shape = tuple(values.shape)
    sparse = message.indices is not None
    ndim = schema.sparse_ndim if sparse else schema.dense_ndim
    if ndim is None:
        return f"{message.kind} payload must be {schema.describe()}, got a {'sparse' if sparse else 'dense'} one"
    if len(shape) != ndim:
        return f"{message.kind} values of shape {shape}; expected {schema.describe()}"
    if schema.columns is not None and shape[-1] != schema.columns:
        return f"{message.kind} values of shape {shape}; expected {schema.describe()}"
    if schema.length is not None and shape[0] != schema.length:
        return f"{message.kind} values of shape {shape}; expected {schema.describe()}"
    if schema.non_empty and values.numel() == 0:
        return f"{message.kind} payload is empty"
    if values.dtype == torch.bool or (schema.floating and not values.is_floating_point()):
        return f"{message.kind} values of dtype {values.dtype}; expected floating point" if schema.floating \
            else f"{message.kind} values of dtype {values.dtype}; expected numbers"
    dense_shape = tuple(message.shape)
    if sparse:
        if len(dense_shape) != schema.shape_ndim:
            return f"sparse {message.kind} with a dense shape of {dense_shape}; expected {schema.describe()}"
        if message.kind == "bev" and shape[1] != dense_shape[0]:
            return f"sparse bev cells of {shape[1]} channels for a dense shape of {dense_shape}"
    elif dense_shape:
        return f"dense {message.kind} with a dense shape {dense_shape} (only sparse messages carry one)"
    return None
