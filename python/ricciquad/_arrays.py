"""Argument checks of the public API: numpy arrays of any float/int dtype and memory order in,
C-contiguous float64 / int32 arrays out, or InputError with what is wrong."""
from __future__ import annotations

import numpy as np

from ._core import InputError


def vertex_array(V) -> np.ndarray:
    """V as a C-contiguous n×3 float64 array; InputError for another shape or a non-real dtype."""
    array = np.asarray(V)
    if array.dtype.kind not in "fiu":
        raise InputError(f"vertices must be real numbers, got dtype {array.dtype}")
    if array.ndim != 2 or array.shape[1] != 3:
        raise InputError(f"vertices must be an n×3 array, got shape {array.shape}")
    return np.ascontiguousarray(array, dtype=np.float64)


def face_arrays(F, vertex_count: int):
    """Faces as (offsets, indices) int32 arrays: F is an m×k integer array (k ≥ 3) or a sequence
    of index sequences. InputError for a wrong shape, a non-integer dtype or an index outside
    [0, vertex_count)."""
    if isinstance(F, np.ndarray) or (len(F) and not hasattr(F[0], "__len__")):
        array = np.asarray(F)
        if array.ndim != 2 or array.shape[1] < 3:
            raise InputError(f"faces must be an m×k array with k ≥ 3 vertex indices per face, got shape {array.shape}")
        sizes = np.full(array.shape[0], array.shape[1], dtype=np.int64)
        flat = array.reshape(-1)
    else:
        rows = [np.asarray(face) for face in F]
        for i, face in enumerate(rows):
            if face.ndim != 1 or face.size < 3:
                raise InputError(f"face {i} must list at least 3 vertex indices, got shape {face.shape}")
        sizes = np.array([face.size for face in rows], dtype=np.int64)
        flat = np.concatenate(rows) if rows else np.zeros(0, dtype=np.int64)
    if flat.size and flat.dtype.kind not in "iu":
        raise InputError(f"face indices must be integers, got dtype {flat.dtype}")
    if flat.size:
        low, high = flat.min(), flat.max()
        if low < 0 or high >= vertex_count:
            bad = int(np.flatnonzero((flat < 0) | (flat >= vertex_count))[0])
            face = int(np.searchsorted(np.cumsum(sizes), bad, side="right"))
            raise InputError(f"face {face} has vertex index {int(flat[bad])} outside [0, {vertex_count})")
    offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int32)
    return offsets, np.ascontiguousarray(flat, dtype=np.int32)
