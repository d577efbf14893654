"""skyleaf.Scene: a plant's triangles, its leaves and its Embree scene, kept between scorings."""
from __future__ import annotations

import os
from typing import Any, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _skyleaf

ArrayLike = Any


def _rows3(name: str, a: ArrayLike, integer: bool) -> np.ndarray:
    """``a`` as a C-contiguous (N, 3) float64 or int64 array; ValueError otherwise."""
    arr = np.asarray(a)
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise ValueError(f"{name} must have shape (N, 3), not {arr.shape}")
    if integer:
        if arr.dtype == np.bool_ or not np.issubdtype(arr.dtype, np.integer):
            raise ValueError(f"{name} must hold integers (vertex indices), not {arr.dtype}")
        if arr.dtype == np.uint64 and arr.size and arr.max() > np.iinfo(np.int64).max:
            raise ValueError(f"{name} holds a vertex index beyond int64")
        return np.ascontiguousarray(arr, dtype=np.int64)
    if not (np.issubdtype(arr.dtype, np.floating) or np.issubdtype(arr.dtype, np.integer)):
        raise ValueError(f"{name} must hold numbers (metres), not {arr.dtype}")
    return np.ascontiguousarray(arr, dtype=np.float64)


def _plot_text(plot: Optional[Tuple[float, float]]) -> Optional[str]:
    """A plot size (x, y) in metres as --plot's "X,Y" (repr: exactly the floats)."""
    if plot is None:
        return None
    try:
        x, y = (float(v) for v in plot) if not isinstance(plot, (str, bytes)) else (None, None)
    except (TypeError, ValueError):
        x = y = None
    if x is None or y is None:
        raise ValueError(f"plot is an (x, y) pair of metres, not {plot!r}")
    return f"{x!r},{y!r}"


def _leaf_ids(a: ArrayLike, triangles: int) -> np.ndarray:
    arr = np.asarray(a)
    if arr.ndim != 1:
        raise ValueError(f"leaf_ids must be one id per triangle, shape ({triangles},), not {arr.shape}")
    if arr.size and not np.issubdtype(arr.dtype, np.integer):
        raise ValueError(f"leaf_ids must hold integers, not {arr.dtype}")
    return np.ascontiguousarray(arr, dtype=np.int64)


class Scene:
    """A plant ready to be scored: triangles in ENU metres (x east, y north, z up), each
    in a leaf, and the Embree BVH over them, built once and kept.

    Build it from numpy arrays::

        Scene(vertices, triangles, leaf_ids, leaf_names={0: "blade"})

    with ``vertices`` float64 (V, 3) in metres, ``triangles`` integer (T, 3) vertex
    indices (counter-clockwise seen from the front face), ``leaf_ids`` integer (T,) >= 0:
    the leaf (organ) of each triangle. Leaves are numbered in order of first appearance;
    a leaf is named ``leaf_names[id]`` (a mapping id -> name, or a sequence indexed by
    id) or ``"leaf_<id>"``, and reported under its id, as a PLY file's ``leaf_id`` is.
    Every triangle is kept, so the per-triangle results line up with ``triangles``
    (zero-area triangles receive nothing). Or read a plant with Scene.from_file() (also as
    the tile of a periodic field) or a scene file of meshes and instances with
    Scene.from_scene_file().

    ``refit``: how update_vertices() updates the BVH. False (default): it is rebuilt
    (Embree's MEDIUM quality, the command's), so results equal a new Scene of the moved
    vertices bit for bit. True: the scene is built as Embree's two-level dynamic BVH
    whose triangles are only refitted after a move (RTC_BUILD_QUALITY_REFIT); its
    answers may differ from the command's on rays through an exact edge.

    Raises ValueError for arrays of the wrong shape or dtype, indices out of range,
    non-finite vertices, negative leaf ids or names of ids no triangle has.
    """

    def __init__(self, vertices: ArrayLike, triangles: ArrayLike, leaf_ids: ArrayLike,
                 leaf_names: Optional[Union[Mapping[int, str], Sequence[str]]] = None, *, refit: bool = False):
        v = _rows3("vertices", vertices, integer=False)
        t = _rows3("triangles", triangles, integer=True)
        ids = _leaf_ids(leaf_ids, len(t))
        if leaf_names is None:
            names = {}
        elif isinstance(leaf_names, Mapping):
            names = {int(k): str(n) for k, n in leaf_names.items()}
        elif isinstance(leaf_names, str):
            raise ValueError("leaf_names is a mapping id -> name or a sequence of names indexed by id")
        else:
            used = set(np.unique(ids).tolist())
            names = {i: str(n) for i, n in enumerate(leaf_names) if i in used}
        self._native = _skyleaf._Scene.from_arrays(v, t, ids, names, bool(refit))

    @classmethod
    def from_file(cls, path: Union[str, os.PathLike], up: str = "z", unit: str = "m", north_deg: float = 0.0,
                  *, refit: bool = False, periodic: bool = False,
                  plot: Optional[Tuple[float, float]] = None) -> "Scene":
        """Reads an OBJ or PLY plant as ``skyleaf score`` does (--up z|y, --unit m|cm|mm,
        --north-deg): its leaves from PLY leaf_id, OBJ groups, colours or connected
        components; degenerate faces skipped and counted (see ``warnings``), polygons
        triangulated (``source_face`` maps each triangle to its file face).

        ``periodic=True`` (--periodic): the plant is one tile of an infinite field of
        copies (docs/canopy.md), the tile its x/y bounds or ``plot=(x, y)`` metres
        (--plot X,Y) centred on them; rays leaving the tile re-enter on the other side.
        Such a scene is built once: its vertices cannot be moved."""
        scene = cls.__new__(cls)
        scene._native = _skyleaf._Scene.from_file(os.fspath(path), up, unit, float(north_deg), bool(refit),
                                                  bool(periodic), _plot_text(plot))
        return scene

    @classmethod
    def from_scene_file(cls, path: Union[str, os.PathLike], *, instances: Optional[str] = None,
                        periodic: bool = False, plot: Optional[Tuple[float, float]] = None) -> "Scene":
        """Reads a scene file (JSON or CSV, docs/scene.md) as ``skyleaf score --scene FILE``
        does: its meshes placed by their instance tables, receivers and occluders.
        ``instances`` (--instances, e.g. "0-3,7"): the copies that receive; the others
        still cast shadows (traced as Embree instances). ``periodic``/``plot`` as in
        from_file() (--periodic, --plot). Results gain the leaf table's ``mesh`` and
        ``instance`` columns (a leaf id repeats in every copy). Built once: the vertices
        of a scene cannot be moved. Each mesh's frame is the scene file's own (its
        ``up``, ``unit`` and ``transform`` keys). ValueError names the file and entry of
        a bad scene."""
        scene = cls.__new__(cls)
        scene._native = _skyleaf._Scene.from_scene_file(os.fspath(path), instances or "", bool(periodic),
                                                        _plot_text(plot))
        return scene

    @property
    def periodic(self) -> bool:
        """Whether the scene is one tile of a periodic field."""
        return bool(self._native.periodic)

    @property
    def instances(self) -> Optional[str]:
        """A scene file's receiving copies as given (None: all)."""
        return self._native.instances or None

    def update_vertices(self, vertices: ArrayLike) -> None:
        """Moves every vertex (a plant that grew: same triangles and leaves), float64 (V, 3).

        The vertex buffer of the same Embree scene is rewritten (about the new bounds'
        centre, as a new scene would be) and committed again: the BVH is rebuilt at
        Embree's MEDIUM quality, or refitted when the scene was made with refit=True.
        Either way no device, scene or buffer is made anew; ``bvh_seconds`` is the
        update's time. ValueError (a wrong shape, a non-finite coordinate, a periodic
        tile or a scene file's scene) leaves the scene as it was. Safe against score() on other threads (they wait).
        """
        self._native.update_vertices(_rows3("vertices", vertices, integer=False))

    @property
    def vertices(self) -> np.ndarray:
        """A copy of the vertices, float64 (V, 3), ENU metres."""
        return self._native.vertices

    @property
    def triangles(self) -> np.ndarray:
        """A copy of the triangles' vertex indices, int64 (T, 3)."""
        return self._native.triangles

    @property
    def triangle_leaf(self) -> np.ndarray:
        """Each triangle's leaf, int64 (T,): an index into leaf_names / leaf_ids."""
        return self._native.triangle_leaf

    @property
    def source_face(self) -> np.ndarray:
        """Each triangle's face in the file (or in the arrays), int64 (T,)."""
        return self._native.source_face

    @property
    def leaf_names(self) -> list:
        """The leaves' names, in leaf order."""
        return self._native.leaf_names

    @property
    def leaf_ids(self) -> np.ndarray:
        """The ids the leaves are reported under (the file's or the array's), int64."""
        return self._native.leaf_ids

    @property
    def refit(self) -> bool:
        """Whether update_vertices() refits the BVH (True) or rebuilds it (False)."""
        return self._native.refit

    @property
    def bvh_seconds(self) -> float:
        """Wall time of the last BVH build or update, s."""
        return self._native.bvh_seconds

    @property
    def warnings(self) -> list:
        """What the reader found odd but did not stop for (skipped faces, ...)."""
        return self._native.warnings

    def __repr__(self) -> str:
        return (f"<skyleaf.Scene {len(self.triangles)} triangles, {len(self.leaf_names)} leaves"
                f" ({self._native.leaf_source})>")
