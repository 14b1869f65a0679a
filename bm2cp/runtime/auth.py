"""Message authentication: HMAC-SHA256 (RFC 2104, FIPS 198-1) with one key per fleet, from the standard library.

The tag covers the whole frame before it (header, body and CRC), so sender id, timestamp and pose are
authenticated with the payload; it is compared in constant time (:func:`hmac.compare_digest`).
"""

from __future__ import annotations

import hashlib
import hmac

TAG_BYTES = hashlib.sha256().digest_size


def sign(key: bytes, data: bytes) -> bytes:
    """The 32-byte HMAC-SHA256 tag of ``data`` under ``key``."""
    return hmac.new(key, data, hashlib.sha256).digest()


def verify(key: bytes, data: bytes, tag: bytes) -> bool:
    """Whether ``tag`` is ``data``'s tag under ``key`` (constant-time)."""
    return len(tag) == TAG_BYTES and hmac.compare_digest(sign(key, data), tag)
