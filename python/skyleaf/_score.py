"""skyleaf.score() and Result: per-triangle and per-leaf light as numpy arrays."""
from __future__ import annotations

import json
import os
from typing import Any, Optional, Union

import numpy as np

from . import _skyleaf
from ._scene import Scene
from ._sky import Sky


def _table(columns) -> np.ndarray:
    """A structured array from (name, values) columns of equal length."""
    arrays = [(name, np.asarray(values)) for name, values in columns]
    # red_far_red holds None where it has no value: an object column always, so its
    # dtype does not depend on the plant.
    dtype = [(name, "O" if a.dtype.kind in "OU" or name in ("name", "red_far_red") else a.dtype) for name, a in arrays]
    n = len(arrays[0][1]) if arrays else 0
    table = np.empty(n, dtype=dtype)
    for name, a in arrays:
        table[name] = a
    return table


class Result:
    """What one plant received under one sky (the files of ``skyleaf score``).

    Attributes:
        triangles: structured array, one row per triangle of the Scene, with the
            per-face values of the command's PLY: ``flux_w`` (W, both faces),
            ``irradiance_w_m2``, ``sunlit_fraction``, ``flux_sun_w``, ``flux_sky_w``,
            ``flux_ground_w``, ``flux_front_w``, ``flux_back_w``, ``receiver`` (1/0)
            and, with ``optics``, ``B_absorbed_w`` per band B (both faces, direct and
            scattered). Non-receivers hold 0.
        leaves: structured array, one row per receiving leaf, with the columns of
            leaves.csv: ``leaf_id``, ``name``, ``triangles``, ``area_m2`` (one-sided),
            ``flux_w``, ``irradiance_w_m2``, ``flux_sun_w``, ``flux_sky_w``,
            ``flux_ground_w``, ``flux_front_w``, ``flux_back_w``, ``sunlit_fraction``,
            ``closed_shell`` and, over a time span, ``energy_j``. With ``optics``, also
            leaves.csv's per-band columns: for each band B of the optics file (``-`` as
            ``_``) ``B_direct_sun_w``, ``B_direct_sky_w``, ``B_direct_ground_w``,
            ``B_scattered_w``, ``B_scattered_front_w``, ``B_scattered_back_w``, ``B_incident_w``, ``B_absorbed_w``,
            ``B_scattered_error_w``, then ``par_absorbed_umol_s`` for a band ``par`` and
            ``red_far_red`` when both ``red`` and ``far-red`` have wavelength ranges: the
            photon ratio as a float, or None where no far-red reaches the leaf (the
            command leaves that cell of leaves.csv empty; no result holds NaN or Inf),
            so an object column: ``np.array(r.leaves["red_far_red"], dtype=float)``
            turns the Nones into NaN when that is wanted.
        summary: the summary.json content as a dict (inputs, counts, seconds, totals;
            with ``optics`` also ``optics`` and ``scattering``, the latter with each
            band's bounces and energy balance).
        trace_seconds: wall time of the ray tracing alone, s.
        face_incident: with ``optics``, per band name, ``(front_w, back_w)``: each
            triangle's incident power (direct + scattered) per face, W.

    In the paper's relative mode the fluxes are in Lz sr m2, not W (see summary["units"]).
    """

    def __init__(self, native: Any):
        self.triangles: np.ndarray = _table(native.triangle_columns)
        self.leaves: np.ndarray = _table(native.leaf_columns)
        self.summary: dict = json.loads(native.summary_json)
        self.trace_seconds: float = native.trace_seconds
        #: With optics: per band, (front_w, back_w) per triangle, the power arriving on
        #: each face, direct and scattered (0 for non-receivers).
        self.face_incident: dict = dict(native.face_incident)

    # The per-triangle parts by their short names.
    @property
    def front_w(self) -> np.ndarray:
        """Flux on each triangle's front face, W (a view of triangles["flux_front_w"])."""
        return self.triangles["flux_front_w"]

    @property
    def back_w(self) -> np.ndarray:
        """Flux on each triangle's back face, W."""
        return self.triangles["flux_back_w"]

    @property
    def sun_w(self) -> np.ndarray:
        """Flux from the sun lights, W."""
        return self.triangles["flux_sun_w"]

    @property
    def sky_w(self) -> np.ndarray:
        """Flux from the sky lights, W."""
        return self.triangles["flux_sky_w"]

    @property
    def ground_w(self) -> np.ndarray:
        """Flux from the ground light, W."""
        return self.triangles["flux_ground_w"]

    def to_pandas(self):
        """The leaf table as a pandas DataFrame (pandas is imported only here)."""
        import pandas as pd

        return pd.DataFrame({name: self.leaves[name] for name in self.leaves.dtype.names})

    def __repr__(self) -> str:
        total = self.summary.get("total", {}).get("flux_w", 0.0)
        return f"<skyleaf.Result {len(self.triangles)} triangles, {len(self.leaves)} leaves, {total:.6g} W>"


def score(scene: Scene, sky: Sky, samples: int = 1, sides: str = "two", receivers: Optional[str] = None,
          penumbra: Optional[int] = None,
          optics: Union[str, os.PathLike, None] = None, bounces: Optional[int] = None,
          scatter_tol: Optional[float] = None, scatter_rays: Optional[int] = None,
          ground_plane: Union[bool, float] = False, ground_cells: int = 256, ground_samples: int = 2) -> Result:
    """Traces ``scene`` under ``sky``: what ``skyleaf score`` computes, as arrays.

    Args:
        samples: sample points per triangle m, a square: 1 (centroid), 4, 9, ... (--samples).
        penumbra: adaptive penumbra sampling (docs/penumbra.md; --penumbra MAX): each
            triangle and light first traces 4 points, and MAX (a square, 4 ... 1024) only
            where they disagree; a pair's result then equals ``samples=MAX``. Leave
            ``samples`` at 1 with it. None: ``samples`` points everywhere.
        sides: "two" (both faces receive, reported apart) or "front" (--sides).
        receivers: a regular expression (ECMAScript) a leaf's whole name must match to
            receive; None: every leaf. The others still cast shadows (--receivers).
        optics: an optics file, CSV or JSON (docs/optics.md): leaves reflect and
            transmit, and each band's light is carried through its bounces
            (docs/scattering.md; --optics). None: direct light only.
        bounces: with ``optics``, at most this many bounces (default 100; --bounces).
        scatter_tol: with ``optics``, stop when a bounce changes no leaf by more than
            this share (default 1e-3; --scatter-tol).
        scatter_rays: with ``optics``, rays per face, traced once (default 64;
            --scatter-rays).
        ground_plane: True, or a height z in metres (--ground-plane [Z]): a horizontal
            Lambertian ground plane under the plant (docs/ground.md) at the mesh's lowest
            point (or z), lit by the sky and shaded by the plant, that lights the leaves in
            place of the sky's ground light (at the sky's albedo; with ``optics``, at the
            optics file's ground albedo, as part of the scattering). Under a periodic
            scene it is the tile's. The sky must record its albedo (a skyleaf.sky()).
        ground_cells: cells along the plane's longer side (--ground-cells).
        ground_samples: k x k points per cell (--ground-samples).

    The GIL is released while tracing; Embree and TBB use every core. Results are the
    same bit for bit for any thread count, and equal the command's files.

    Raises:
        ValueError: a bad sample count, side or pattern, a scatter knob without
            ``optics``, a missing or bad optics file (naming the file and line), or a
            sky the scattering cannot use (relative), with the command's message.
    """
    if not isinstance(scene, Scene):
        raise TypeError(f"scene must be a skyleaf.Scene, not {type(scene).__name__}")
    if not isinstance(sky, Sky):
        raise TypeError(f"sky must be a skyleaf.Sky, not {type(sky).__name__}")
    return Result(_skyleaf.score(scene._native, sky._native, int(samples),
                                 None if penumbra is None else int(penumbra), sides, receivers or "",
                                 None if optics is None else os.fspath(optics),
                                 None if bounces is None else int(bounces),
                                 None if scatter_tol is None else float(scatter_tol),
                                 None if scatter_rays is None else int(scatter_rays),
                                 ground_plane is not False,
                                 None if isinstance(ground_plane, bool) else float(ground_plane),
                                 int(ground_cells), int(ground_samples)))
