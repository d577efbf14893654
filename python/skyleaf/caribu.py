"""skyleaf.caribu: CARIBU's files and CARIBU's answer, computed by skyleaf.

A front end for code written against CARIBU (openalea/caribu, CaribuScene.run)::

    from skyleaf import caribu
    out = caribu.run("filterT.can", "zenith.light", opt="par.opt", unit="cm")
    out["Ei"]      # {label: incident irradiance per m2 of the label}
    out["Eabs"]    # {label: absorbed irradiance per m2}
    out["area"]    # {label: area, m2}

The readers are the caribu layer's (src/skyleaf/caribu, docs/caribu.md): bad files
raise ValueError naming the file and the line. ``direct=True`` is CARIBU's ray casting
(first-order interception); ``direct=False`` carries the light the labels reflect and
transmit (their .opt optics) and the soil's reflection through skyleaf's scattering
(docs/scattering.md) in place of Canestra's radiosity.

Conventions, from CARIBU's source (openalea/caribu, docs/caribu.md "Python"):

- Lights: ``E`` is the irradiance of a horizontal plane, per m2, ``(vx, vy, vz)`` the
  direction the light travels (CaribuScene.getIncidentEnergy; run converts E to the
  scene unit, ``e * conv_unit ** 2``).
- Outputs are per m2 and areas in m2 whatever the scene unit (CaribuScene._convert:
  ``area * meter_square``, ``Eabs, Ei, Ei_sup, Ei_inf / meter_square``).
- Per label, ``area`` is the sum of its triangles' areas and every other variable the
  area-weighted mean of its triangles' values (CaribuScene.run: ``_agregate(...,
  sum)`` for area, ``_wsum`` otherwise).
- ``Ei_sup`` / ``Ei_inf``: incident irradiance on the upper / lower face (the front
  face (v1 - v0) x (v2 - v0) is "sup", docs/caribu.md).
- ``Eabs = (1 - rho_sup - tau_sup) * Ei_sup + (1 - rho_inf - tau_inf) * Ei_inf``: the
  energy each face absorbs, per area (caribu.py raycasting: "Eabs: the surfacic density
  of energy absorbed by the triangles (absorbed_energy / area)").
- ``Ei = Eabs / alpha`` with CARIBU's mean absorptance
  ``alpha = 1 - (rho_sup + tau_sup + rho_inf + tau_inf) / 2`` (caribu.py
  ``get_incident`` and ``_absorptance``; an opaque material's alpha is 1 - rho), or Eabs
  where alpha is 0. For optics equal on both faces this is Ei_sup + Ei_inf, the light
  reaching both faces; for unequal ones it is CARIBU's "mean estimate", kept as CARIBU
  computes it.
- Without an .opt every label takes CaribuScene's ``default_material = (0.06, 0.07)``
  (rho, tau) on both faces.
"""
from __future__ import annotations

import json
import os
import re
import tempfile
from typing import Any, Dict, Iterable, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _skyleaf
from ._scene import Scene
from ._score import score as _score
from ._sky import Sky

PathLike = Union[str, os.PathLike]

#: CaribuScene.default_material: (rho, tau) of a label when no .opt is given.
DEFAULT_MATERIAL = (0.06, 0.07)

class CanScene:
    """A CARIBU scene: a skyleaf Scene with one leaf per label, and the labels.

    Attributes:
        scene: the skyleaf.Scene (ENU metres; leaf i is label i, reported under the
            label's value as its leaf id).
        triangle_label: int64 (T,), each triangle's index into the label arrays.
        label: uint64 (L,), the labels (species*10**11 + plant*10**6 + organ*10**3 +
            element, label.py); ``species``, ``plant``, ``organ``, ``element``: int64 (L,).
        pattern: the pattern file the scene was built as a periodic tile of, or None.
        unit: the scene unit it was read in ("m", "cm" or "mm").
    """

    def __init__(self, native_scene: Any, triangle_label: np.ndarray, labels: tuple, pattern: Optional[str],
                 unit: str):
        self.scene = Scene.__new__(Scene)
        self.scene._native = native_scene
        self.triangle_label: np.ndarray = triangle_label
        self.label, self.species, self.plant, self.organ, self.element = labels
        self.pattern = pattern
        self.unit = unit

    @property
    def opaque(self) -> np.ndarray:
        """Per label: organ 000, an opaque primitive (stem, or soil with species 0)."""
        return self.organ == 0

    def __repr__(self) -> str:
        tile = f", tile of {self.pattern}" if self.pattern else ""
        return f"<skyleaf.caribu.CanScene {len(self.triangle_label)} triangles, {len(self.label)} labels{tile}>"


def read_can(path: PathLike, unit: str = "m", pattern: Optional[PathLike] = None) -> CanScene:
    """Reads a .can file (docs/caribu.md): coordinates in ``unit`` (CARIBU's scene_unit:
    "m", "cm" or "mm"), z up. With ``pattern`` (a *.8 file, in the same unit) the scene
    is built as one tile of the infinite canopy of that period (``skyleaf score
    --pattern``); such a scene's vertices cannot be moved."""
    pattern_path = os.fspath(pattern) if pattern is not None else ""
    native, triangle_label, labels = _skyleaf.caribu_read_can(os.fspath(path), unit, pattern_path)
    return CanScene(native, triangle_label, labels, pattern_path or None, unit)


def read_lights(path: PathLike) -> Sky:
    """A .light file as a Sky: per line ``E vx vy vz`` (E horizontal irradiance, v the
    direction of travel) becomes a light toward -v with excitance E / |cos(zenith)|."""
    return Sky(_skyleaf.caribu_read_lights(os.fspath(path)))


def lights_from_tuples(lights: Iterable[Tuple[float, Sequence[float]]]) -> Sky:
    """CaribuScene's light list, ``[(E, (vx, vy, vz)), ...]``, as a Sky (read as the same
    lines of a .light file would be, so with the same checks and messages)."""
    lines = []
    for i, light in enumerate(lights):
        try:
            e, (vx, vy, vz) = light
            values = [float(e), float(vx), float(vy), float(vz)]
        except (TypeError, ValueError):
            raise ValueError(f"light {i}: expected (E, (vx, vy, vz)), not {light!r}") from None
        lines.append(" ".join(repr(v) for v in values))
    return Sky(_skyleaf.caribu_parse_lights("\n".join(lines) + "\n", "(lights)"))


def write_lights(sky: Sky, path: PathLike) -> None:
    """Writes any Sky as a .light file (E = excitance * |dz|, v = -direction, 17
    significant digits), atomically. A horizontal light cannot be written: ValueError."""
    _skyleaf.caribu_write_lights(sky._native, os.fspath(path))


def read_opt(path: PathLike) -> dict:
    """A .opt file as ``{"band", "soil_reflectance", "species"}``, species a list (species
    k at index k - 1) of dicts with ``stem_reflectance``, ``rho_sup``, ``tau_sup``,
    ``rho_inf``, ``tau_inf``."""
    band, soil, species = _skyleaf.caribu_read_opt(os.fspath(path))
    keys = ("stem_reflectance", "rho_sup", "tau_sup", "rho_inf", "tau_inf")
    return {"band": band, "soil_reflectance": soil, "species": [dict(zip(keys, s)) for s in species]}


def read_pattern(path: PathLike, unit: str = "m") -> Tuple[float, float, float, float]:
    """A pattern file as (xmin, ymin, xmax, ymax), in metres (the file's ``unit`` times)."""
    return tuple(_skyleaf.caribu_read_pattern(os.fspath(path), unit))


def _scene_of(scene: Any, unit: str, pattern: Optional[PathLike]) -> CanScene:
    if isinstance(scene, CanScene):
        wanted = os.fspath(pattern) if pattern is not None else None
        if wanted is not None and wanted != scene.pattern:
            raise ValueError("a CanScene's pattern is fixed when it is read: read_can(path, pattern=...)")
        return scene
    if isinstance(scene, (str, os.PathLike)):
        return read_can(scene, unit=unit, pattern=pattern)
    if isinstance(scene, Mapping):
        return _scene_of_dict(scene, unit, pattern)
    raise TypeError(f"scene is a .can path, a CanScene or a {{label: [triangles]}} dict, not {type(scene).__name__}")


def _scene_of_dict(scene: Mapping, unit: str, pattern: Optional[PathLike]) -> CanScene:
    """CaribuScene's scene dict {label: [((x, y, z), (x, y, z), (x, y, z)), ...]}: written
    as the .can text it stands for (repr of each coordinate, so exactly) and read."""
    lines = []
    for label, triangles in scene.items():
        text = str(label)
        for t in triangles:
            corners = np.asarray(t, dtype=np.float64)
            if corners.shape != (3, 3):
                raise ValueError(f"label {text}: a triangle is three (x, y, z) points, not shape {corners.shape}")
            lines.append(f"p 1 {text} 3 " + " ".join(repr(float(c)) for c in corners.ravel()))
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "scene.can")
        with open(path, "w") as f:
            f.write("\n".join(lines) + "\n")
        return read_can(path, unit=unit, pattern=pattern)


def _sky_of(lights: Any) -> Sky:
    if isinstance(lights, Sky):
        return lights
    if isinstance(lights, (str, os.PathLike)):
        return read_lights(lights)
    return lights_from_tuples(lights)


def _areas_m2(scene: Scene) -> np.ndarray:
    v = scene.vertices
    t = scene.triangles
    return 0.5 * np.linalg.norm(np.cross(v[t[:, 1]] - v[t[:, 0]], v[t[:, 2]] - v[t[:, 0]]), axis=1)


def _per_label(values: np.ndarray, area: np.ndarray, label: np.ndarray, labels: int) -> np.ndarray:
    """CaribuScene's _wsum per label: sum(value * area) / sum(area), 0 for no area."""
    area_sum = np.bincount(label, weights=area, minlength=labels)
    weighted = np.bincount(label, weights=values * area, minlength=labels)
    out = np.zeros(labels)
    np.divide(weighted, area_sum, out=out, where=area_sum > 0)
    return out


def _opt_paths(opt: Any) -> list:
    if opt is None:
        return []
    if isinstance(opt, (str, os.PathLike)):
        return [os.fspath(opt)]
    return [os.fspath(o) for o in opt]


def _scatter_optics(can: CanScene, opts: Sequence[str]) -> Tuple[dict, list]:
    """The optics file (docs/optics.md, JSON) of the .opt files on this scene: one band per
    .opt, named by its stem as CaribuScene names bands, of share 1 (CARIBU lights each
    band with the same lights, in that band's units); per label one surface entry, its
    leaf by its exact name, with caribu_label_optics' sup optics on the front face and
    inf on the back (a stem or the soil label opaque); the ground's albedo the soil's."""
    label_values = np.ascontiguousarray(can.label, dtype=np.int64)
    bands, ground, per_band = [], {}, []
    for path in opts:
        band, soil, rho_sup, tau_sup, rho_inf, tau_inf = _skyleaf.caribu_label_optics(label_values, path)
        bands.append({"name": band, "share": 1.0})
        ground[band] = soil
        per_band.append((band, rho_sup, tau_sup, rho_inf, tau_inf))
    names = can.scene.leaf_names
    surfaces = []
    for i, name in enumerate(names):
        optics = {}
        for band, rho_sup, tau_sup, rho_inf, tau_inf in per_band:
            optics[band] = {"front": {"reflectance": float(rho_sup[i]), "transmittance": float(tau_sup[i])},
                            "back": {"reflectance": float(rho_inf[i]), "transmittance": float(tau_inf[i])}}
        surfaces.append({"leaves": re.escape(name), "optics": optics})
    return {"bands": bands, "surfaces": surfaces, "ground": ground}, per_band


def run(scene: Any, lights: Any = ((1.0, (0.0, 0.0, -1.0)),), *, pattern: Optional[PathLike] = None,
        opt: Union[PathLike, Sequence[PathLike], None] = None, unit: str = "m", direct: bool = True,
        infinite: Optional[bool] = None, samples: int = 1, per_triangle: bool = False, soil: bool = True,
        soil_z: Optional[float] = None, scatter_rays: int = 64, bounces: int = 100, scatter_tol: float = 1e-3,
        soil_cells: int = 32) -> Dict[str, Any]:
    """CARIBU's aggregated result of ``CaribuScene(scene, light, pattern, opt,
    scene_unit=unit).run(direct=direct, infinite=pattern is not None, split_face=True,
    simplify=True)``, computed by skyleaf's ray tracer (and, for ``direct=False``, its
    scattering, docs/scattering.md).

    Args:
        scene: a .can path, a CanScene (read_can), or CARIBU's scene dict
            ``{label: [triangles as three (x, y, z)]}`` (labels as CARIBU's numbers).
        lights: a .light path, a Sky, or CARIBU's ``[(E, (vx, vy, vz)), ...]``
            (default CaribuScene.default_light, one vertical light of E = 1).
        pattern: a *.8 file: the scene is one tile of an infinite canopy (CARIBU's
            ``infinite=True``); None: the scene stands alone.
        opt: a .opt file, or a list of them (one band each, named by the file's stem);
            None: DEFAULT_MATERIAL for every label (direct=True only).
        unit: the scene unit (CARIBU's scene_unit), "m", "cm" or "mm", for a path or a
            dict (a CanScene keeps the unit it was read in).
        direct: True: first-order interception only (CARIBU's ray casting). False: the
            light reflected and transmitted by the leaves and stems (each label's .opt
            species: sup optics on the upper face, inf on the lower, a stem's
            reflectance on both) is carried through skyleaf's bounces until no label
            changes by more than ``scatter_tol``, CARIBU's radiosity answered by
            skyleaf's transport rather than by Canestra's.
        infinite: must agree with ``pattern`` when given (CARIBU's flag).
        samples: sample points per triangle (skyleaf's --samples; 1 = centroid).
        per_triangle: also return CARIBU's raw per-triangle lists under "raw".
        soil: direct=False: a Lambertian soil of the .opt's ``s`` reflectance takes part
            (skyleaf's ground plane: lit and shaded by the scene, the tile's under a
            pattern); False: a black soil.
        soil_z: its height in the scene unit (default 0, or the scene's lowest point
            when that is below 0).
        scatter_rays, bounces, scatter_tol, soil_cells: the transport's knobs
            (--scatter-rays, --bounces, --scatter-tol, --ground-cells; the soil's
            cells each cast 1024 rays, so 32 x 32 cells, not the command's 256).

    Returns:
        ``{"Eabs", "Ei", "Ei_sup", "Ei_inf", "area"}``, each ``{label: value}`` with the
        label as an int; irradiances per m2 in the lights' unit, areas in m2 (see the
        module's docstring for each convention and its CARIBU source). With several
        .opt files, one such dict per band: ``{band: {...}}``, as CaribuScene.run.
        direct=False adds ``"summary"``: skyleaf's scattering summary (bounces, each
        band's energy balance).
    """
    if infinite is not None and bool(infinite) != (pattern is not None):
        raise ValueError("infinite=True needs a pattern (CARIBU: 'infinite canopy illumination needs a pattern'), "
                         "and a pattern makes the canopy infinite")
    can = _scene_of(scene, unit, pattern)
    sky = _sky_of(lights)
    opts = _opt_paths(opt)
    if not direct:
        if not opts:
            raise ValueError("direct=False needs opt=: the .opt file(s) give what the labels reflect and transmit")
        return _run_scattered(can, sky, opts, samples, per_triangle, soil, soil_z, scatter_rays, bounces,
                              scatter_tol, soil_cells)
    result = _score(can.scene, sky, samples=samples, sides="two")
    area = _areas_m2(can.scene)
    with np.errstate(divide="ignore", invalid="ignore"):
        ei_sup = np.where(area > 0, result.triangles["flux_front_w"] / area, 0.0)
        ei_inf = np.where(area > 0, result.triangles["flux_back_w"] / area, 0.0)
    labels = len(can.label)
    if not opts:
        rho = np.full(labels, DEFAULT_MATERIAL[0])
        tau = np.full(labels, DEFAULT_MATERIAL[1])
        return _caribu_out(can, area, ei_sup, ei_inf, None, (rho, tau, rho, tau), per_triangle)
    outs = {}
    for path in opts:
        band, _, rho_sup, tau_sup, rho_inf, tau_inf = _skyleaf.caribu_label_optics(
            np.ascontiguousarray(can.label, dtype=np.int64), path)
        outs[band] = _caribu_out(can, area, ei_sup, ei_inf, None, (rho_sup, tau_sup, rho_inf, tau_inf), per_triangle)
    return outs[next(iter(outs))] if len(outs) == 1 else outs


def _caribu_out(can: CanScene, area: np.ndarray, ei_sup: np.ndarray, ei_inf: np.ndarray,
                eabs: Optional[np.ndarray], optics: tuple, per_triangle: bool) -> Dict[str, Any]:
    """CARIBU's per-label dict from per-triangle Ei_sup, Ei_inf (and Eabs, when the
    transport gives it; else from the faces' absorptances)."""
    rho_sup, tau_sup, rho_inf, tau_inf = optics
    tl = can.triangle_label
    labels = len(can.label)
    if eabs is None:
        eabs = (1.0 - rho_sup - tau_sup)[tl] * ei_sup + (1.0 - rho_inf - tau_inf)[tl] * ei_inf
    alpha_mean = (1.0 - (rho_sup + tau_sup + rho_inf + tau_inf) / 2.0)[tl]
    ei = np.where(alpha_mean != 0, eabs / np.where(alpha_mean != 0, alpha_mean, 1.0), eabs)
    keys = [int(k) for k in can.label]
    out: Dict[str, Any] = {}
    for name, values in (("Eabs", eabs), ("Ei", ei), ("Ei_sup", ei_sup), ("Ei_inf", ei_inf)):
        per = _per_label(values, area, tl, labels)
        out[name] = {k: float(v) for k, v in zip(keys, per)}
    out["area"] = {k: float(v) for k, v in zip(keys, np.bincount(tl, weights=area, minlength=labels))}
    if per_triangle:  # each label's triangles in scene order
        order = np.argsort(tl, kind="stable")
        bounds = np.cumsum(np.bincount(tl, minlength=labels))[:-1]
        out["raw"] = {name: {k: part.tolist() for k, part in zip(keys, np.split(values[order], bounds))}
                      for name, values in (("Eabs", eabs), ("Ei", ei), ("Ei_sup", ei_sup), ("Ei_inf", ei_inf),
                                           ("area", area))}
    return out


def _run_scattered(can: CanScene, sky: Sky, opts: Sequence[str], samples: int, per_triangle: bool, soil: bool,
                   soil_z: Optional[float], scatter_rays: int, bounces: int, scatter_tol: float,
                   soil_cells: int) -> Dict[str, Any]:
    """One scattering run per .opt (each band in the lights' full power, as CARIBU lights
    each band; one optics file of several bands of share 1 would be refused)."""
    area = _areas_m2(can.scene)
    outs = {}
    for opt in opts:
        optics, ((band, rho_sup, tau_sup, rho_inf, tau_inf),) = _scatter_optics(can, [opt])
        band_sky, ground_plane = sky, False
        if soil:
            lowest = float(can.scene.vertices[:, 2].min())
            ground_plane = min(0.0, lowest) if soil_z is None else float(soil_z) * _unit_m(can.unit)
            band_sky = Sky(_skyleaf.caribu_sky_with_albedo(sky._native, float(optics["ground"][band])))
        else:
            optics["ground"] = {band: 0.0}
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "caribu_optics.json")
            with open(path, "w") as f:
                json.dump(optics, f)
            result = _score(can.scene, band_sky, samples=samples, sides="two", optics=path, scatter_rays=scatter_rays,
                            bounces=bounces, scatter_tol=scatter_tol, ground_plane=ground_plane,
                            ground_cells=soil_cells)
        front, back = result.face_incident[band]
        absorbed = result.triangles[band.replace("-", "_") + "_absorbed_w"]
        safe = np.where(area > 0, area, 1.0)
        ei_sup = np.where(area > 0, front / safe, 0.0)
        ei_inf = np.where(area > 0, back / safe, 0.0)
        eabs = np.where(area > 0, absorbed / safe, 0.0)
        out = _caribu_out(can, area, ei_sup, ei_inf, eabs, (rho_sup, tau_sup, rho_inf, tau_inf), per_triangle)
        out["summary"] = result.summary.get("scattering", {})
        outs[band] = out
    return outs[next(iter(outs))] if len(outs) == 1 else outs


def _unit_m(unit: str) -> float:
    return {"m": 1.0, "cm": 0.01, "mm": 0.001}[unit]
