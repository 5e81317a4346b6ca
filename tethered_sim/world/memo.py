"""A small memo of samples keyed on (what determines them, the sample times), bounded in bytes."""
from __future__ import annotations

import dataclasses

import numpy as np

__all__ = ["MEMO_BYTES", "SampleMemo", "nbytes"]

MEMO_BYTES = 32 * 2 ** 20      # default bound of one memo: the samples of about 100,000 times


def nbytes(value) -> int:
    """Bytes of the arrays in a sample (an array, a tuple or list of them, or a dataclass holding them)."""
    if isinstance(value, np.ndarray):
        return value.nbytes
    if isinstance(value, (tuple, list)):
        return sum(nbytes(v) for v in value)
    if dataclasses.is_dataclass(value):
        return sum(nbytes(getattr(value, f.name)) for f in dataclasses.fields(value))
    return 0


class SampleMemo:
    """The last few samples per (key, times): repeated samples of the same motion on the same times hit.
    Only exact repeats hit (same key, bitwise equal times); callers get copies.

    At most `size` items and `max_bytes` bytes (times and values): a sample larger than that is not kept,
    so the memo never holds more than one bound's worth of memory."""

    def __init__(self, size: int = 2, max_bytes: int = MEMO_BYTES):
        self.size, self.max_bytes = size, max_bytes
        self._items: list = []          # (key, t, value, bytes), most recent last

    @property
    def bytes(self) -> int:
        return sum(item[3] for item in self._items)

    def get(self, key, t: np.ndarray):
        if key is None:
            return None
        for i, (k, kt, value, _) in enumerate(self._items):
            if k == key and kt.shape == t.shape and np.array_equal(kt, t):
                self._items.append(self._items.pop(i))
                return value
        return None

    def put(self, key, t: np.ndarray, value) -> None:
        size = t.nbytes + nbytes(value)
        if key is None or self.size < 1 or size > self.max_bytes:
            return
        self._items.append((key, t.copy(), value, size))
        del self._items[:-self.size]
        while self.bytes > self.max_bytes:
            del self._items[0]

    def clear(self) -> None:
        self._items.clear()
