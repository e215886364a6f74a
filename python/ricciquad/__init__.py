"""ricciquad: conforming all-quad meshes from a flat cone metric (discrete Ricci flow).

The functions mirror the command-line tool (docs/cli.md) on numpy arrays::

    import ricciquad
    V, F = ricciquad.read_mesh("bunny.obj")
    result = ricciquad.quad(V, F, faces=5000)           # automatic cones
    ricciquad.write_mesh("bunny-quads.obj", result.V, result.Q)
    print(result.report["quad_mesh"]["quads"], result.singular)

Every function takes either arrays ``V`` (n×3 floats) and ``F`` (m×k vertex indices, or a
list of index sequences for mixed polygons), or an :class:`Input` from :func:`load` or
:func:`domain`. Errors are :class:`InputError` (bad input, with the CLI's message) and
:class:`NumericalError` (a stage could not reach its goal). The GIL is released while the
C++ pipeline runs; ``progress`` is an optional callable receiving one line per stage.
"""
from __future__ import annotations

import json
import numbers
import os
import warnings
from dataclasses import dataclass, field
from typing import Any, Callable, Optional, Sequence, Union

import numpy as np

from . import _core
from ._arrays import face_arrays, vertex_array
from ._core import Error, Input, InputError, NumericalError

for _public in (Error, Input, InputError, NumericalError):
    _public.__module__ = __name__

__all__ = [
    "Error", "InputError", "NumericalError", "Input", "Flattening", "QuadResult",
    "read_mesh", "write_mesh", "load", "domain", "info", "cones", "flatten", "quad", "sketch_png",
    "has_pictures",
]

Progress = Optional[Callable[[str], Any]]
Cones = Union[None, str, os.PathLike, dict]
MeshLike = Union[Input, np.ndarray, Sequence[Sequence[float]]]


@dataclass
class Flattening:
    """What :func:`flatten` computed: the (possibly refined) triangles and their per-corner uv."""

    V: np.ndarray          # #V×3 float64: the input's vertices first, refinement vertices after
    F: np.ndarray          # #F×3 int32
    uv: np.ndarray         # #F·3×2 float64: row 3f+j is corner j of face f
    report: dict           # the flatten report (docs/formats.md)
    summary: str           # the lines the CLI prints
    warnings: list = field(default_factory=list)


@dataclass
class QuadResult:
    """What :func:`quad` computed: the conforming quad mesh, its singular vertices and skeleton."""

    V: np.ndarray          # #V×3 float64 quad vertices on the input surface
    Q: np.ndarray          # #Q×4 int32, counter-clockwise
    singular: np.ndarray   # int32 indices into V: the quad vertices at cones and corners
    skeleton: list         # the separatrices, each a k×3 float64 polyline
    report: dict           # the quad report (docs/formats.md)
    summary: str           # the lines the CLI prints
    warnings: list = field(default_factory=list)


def read_mesh(path: Union[str, os.PathLike]):
    """Reads .obj .off .ply .stl as written (no welding or checks).

    Returns ``(V, F)``: V n×3 float64 and F an m×k int32 array when every face has k corners,
    else a list of int32 arrays. Raises InputError naming the file and line when it is malformed;
    what the reader skipped (normals, unknown elements, …) comes as Python warnings.
    """
    V, offsets, indices, reader_warnings = _core.read_mesh(os.fspath(path))
    for message in reader_warnings:
        warnings.warn(message, stacklevel=2)
    sizes = np.diff(offsets)
    if sizes.size and np.all(sizes == sizes[0]):
        return V, indices.reshape(-1, int(sizes[0]))
    return V, [indices[offsets[i]:offsets[i + 1]] for i in range(sizes.size)]


def write_mesh(path: Union[str, os.PathLike], V, F) -> None:
    """Writes triangles (m×3) or quads (m×4) by extension: .obj .off .ply .msh .vtk .vtu .inp.

    The file is written atomically: it appears complete or not at all.
    """
    V = vertex_array(V)
    F = np.asarray(F)
    if F.ndim != 2 or F.shape[1] not in (3, 4):
        raise InputError(f"faces must be an m×3 or m×4 array of vertex indices, got shape {F.shape}")
    offsets, indices = face_arrays(F, len(V))
    _core.write_mesh(os.fspath(path), V, indices.reshape(F.shape))


def load(path: Union[str, os.PathLike], progress: Progress = None) -> Input:
    """Reads and validates a mesh file, or reads and triangulates a domain spec (.json), as the CLI's INPUT."""
    return _core.load_file(os.fspath(path), progress)


def domain(spec: Union[dict, str, os.PathLike], progress: Progress = None) -> Input:
    """Triangulates a planar domain spec (docs/formats.md): a dict, or the path of a .json file."""
    if isinstance(spec, dict):
        return _core.load_domain_json(json.dumps(spec), progress)
    return load(spec, progress)


def info(V, F) -> dict:
    """The info command's report of polygons as given: counts, validation findings, topology."""
    V = vertex_array(V)
    offsets, indices = face_arrays(F, len(V))
    return json.loads(_core.info(V, offsets, indices))


def cones(mesh: MeshLike, F=None, *, faces: Optional[int] = None, size: Optional[float] = None,
          align: str = "boundary", max_spread: Optional[float] = None, features: Optional[float] = None,
          progress: Progress = None) -> dict:
    """Automatic cones as a cone spec dict (docs/formats.md), vertex indices of the arrays as given.

    ``features``: a dihedral angle in degrees whose sharper edges are feature curves (the CLI's
    ``--features``), listed in the spec's "features"; None for none.
    """
    source = _input_of(mesh, F)
    size_value, faces_value = _size_arguments(size, faces)
    text = _core.cones(source, size_value, faces_value, _align_curvature(align), _spread(max_spread),
                       _feature_angle(features), progress)
    return json.loads(text)


def flatten(mesh: MeshLike, F=None, *, cones: Cones = None, layout: str = "seamless",
            faces: Optional[int] = None, size: Optional[float] = None, align: str = "boundary",
            max_spread: Optional[float] = None, features: Optional[float] = None,
            progress: Progress = None) -> Flattening:
    """Flattens with the given cones: a flat cone metric by Ricci flow and its (seamless) uv layout.

    ``cones``: None (a domain's own cones, else automatic), "auto", "none" (no interior cones),
    a cone-spec dict or the path of a cone file. ``faces``/``size`` set the automatic cones' spacing.
    ``features``: as for :func:`cones`; each feature curve becomes an axis-aligned iso-line.
    """
    if layout not in ("seamless", "ricci"):
        raise InputError(f"layout must be 'seamless' or 'ricci', got {layout!r}")
    source = _input_of(mesh, F)
    kind, value = _cone_argument(cones)
    size_value, faces_value = _size_arguments(size, faces)
    out = _core.flatten(source, kind, value, layout, size_value, faces_value, _align_curvature(align),
                        _spread(max_spread), _feature_angle(features), progress)
    return Flattening(V=out["V"], F=out["F"], uv=out["uv"], report=json.loads(out["report"]),
                      summary=out["summary"], warnings=list(out["warnings"]))


def quad(mesh: MeshLike, F=None, *, cones: Cones = None, faces: Optional[int] = None,
         size: Optional[float] = None, align: str = "boundary", max_spread: Optional[float] = None,
         features: Optional[float] = None, progress: Progress = None) -> QuadResult:
    """The quad pipeline: a conforming all-quad mesh whose singular vertices are the cones.

    ``faces`` asks for about that many quads, ``size`` for that quad edge in input units (at most
    one of the two). ``cones`` and ``features`` as for :func:`flatten`: every feature curve lies on
    quad edges. Raises NumericalError when no valid quad mesh is found, with the CLI's message
    naming where and what to change.
    """
    source = _input_of(mesh, F)
    kind, value = _cone_argument(cones)
    size_value, faces_value = _size_arguments(size, faces)
    out = _core.quad(source, kind, value, size_value, faces_value, _align_curvature(align), _spread(max_spread),
                     _feature_angle(features), progress)
    return QuadResult(V=out["V"], Q=out["Q"], singular=np.asarray(out["singular"], dtype=np.int32),
                      skeleton=list(out["skeleton"]), report=json.loads(out["report"]), summary=out["summary"],
                      warnings=list(out["warnings"]))


def has_pictures() -> bool:
    """True when the module was built with cairo, so :func:`sketch_png` can draw."""
    return hasattr(_core, "sketch_png")


def sketch_png(path: Union[str, os.PathLike], V, F, marked=(), width: int = 480) -> None:
    """Writes a shaded PNG sketch of triangles or quads (an oblique view), ``marked`` vertices in red."""
    if not has_pictures():
        raise Error("this ricciquad module was built without cairo: no pictures")
    V = vertex_array(V)
    F = np.asarray(F)
    if F.ndim != 2 or F.shape[1] not in (3, 4):
        raise InputError(f"faces must be an m×3 or m×4 array of vertex indices, got shape {F.shape}")
    _offsets, indices = face_arrays(F, len(V))
    marked = [int(v) for v in np.asarray(marked, dtype=np.int64).ravel()]
    _core.sketch_png(os.fspath(path), V, indices.reshape(F.shape), marked, int(width))


def _input_of(mesh: MeshLike, F) -> Input:
    if isinstance(mesh, Input):
        if F is not None:
            raise InputError("give either an Input or the arrays V and F, not both")
        return mesh
    if F is None:
        raise InputError("faces F are missing: give V and F, or an Input from ricciquad.load or ricciquad.domain")
    V = vertex_array(mesh)
    offsets, indices = face_arrays(F, len(V))
    return _core.load_arrays(V, offsets, indices)


def _cone_argument(cones: Cones):
    if cones is None:
        return "default", ""
    if isinstance(cones, dict):
        return "json", json.dumps(cones)
    if isinstance(cones, (str, os.PathLike)):
        text = os.fspath(cones)
        if text in ("auto", "none"):
            return text, ""
        return "path", text
    raise InputError(f"cones must be None, 'auto', 'none', a cone-spec dict or a path, got {type(cones).__name__}")


def _size_arguments(size, faces):
    if size is not None and faces is not None:
        raise InputError("give at most one of size and faces")
    if size is not None and not (np.isfinite(size) and size > 0):
        raise InputError(f"size must be a positive number, got {size}")
    if faces is not None and (int(faces) != faces or not 1 <= faces < 2**31):
        raise InputError(f"faces must be a positive integer, got {faces}")
    return (float(size) if size is not None else 0.0), (int(faces) if faces is not None else 0)


def _align_curvature(align: str) -> bool:
    if align not in ("boundary", "curvature"):
        raise InputError(f"align must be 'boundary' or 'curvature', got {align!r}")
    return align == "curvature"


def _feature_angle(features) -> float:
    if features is None:
        return 0.0
    if isinstance(features, bool) or not isinstance(features, numbers.Real) or not (0 < features < 180):
        raise InputError(f"features must be a dihedral angle in degrees between 0 and 180, or None; got {features!r}")
    return float(features)


def _spread(max_spread) -> float:
    if max_spread is None:
        return 0.0
    if not (np.isfinite(max_spread) and max_spread > 0):
        raise InputError(f"max_spread must be a positive number, got {max_spread}")
    return float(max_spread)
