"""skyleaf.sky() and Sky: a discretized sky as numpy arrays and its sky.json summary."""
from __future__ import annotations

import datetime as _dt
import json
import os
from typing import Any, Optional, Tuple, Union

import numpy as np

from . import _skyleaf
from . import _weather

TimeLike = Union[str, _dt.datetime]

#: The columns of lights.csv, as the fields of Sky.lights.
LIGHT_DTYPE = np.dtype([
    ("id", np.int64),
    ("kind", "U6"),
    ("dx", np.float64),
    ("dy", np.float64),
    ("dz", np.float64),
    ("excitance_w_m2", np.float64),
    ("solid_angle_sr", np.float64),
])


def _iso(t: Optional[TimeLike]) -> Optional[str]:
    """ISO 8601 text of a time: a str as given, a datetime by isoformat() (a naive one
    is read as UTC, or in ``tz`` when given, as the command reads a time without offset)."""
    if t is None or isinstance(t, str):
        return t
    if isinstance(t, _dt.datetime):
        return t.isoformat()
    raise TypeError(f"a time is an ISO 8601 str or a datetime, not {type(t).__name__}")


class Sky:
    """A sky discretized into parallel lights (what ``skyleaf sky`` writes).

    Attributes:
        lights: structured numpy array, one row per light, with the columns of
            lights.csv: ``id``, ``kind`` ("sky", "sun" or "ground"), ``dx, dy, dz``
            (unit direction toward the light, ENU), ``excitance_w_m2`` (W m-2 on a plane
            facing the light; Lz sr in relative mode) and ``solid_angle_sr``.
        summary: the sky.json content as a dict (inputs, units, error budget, sun
            path, energy over the span).
    """

    def __init__(self, native: Any):
        self._native = native
        ids, kinds, directions, excitance, solid_angle = native.light_columns()
        lights = np.empty(len(ids), dtype=LIGHT_DTYPE)
        lights["id"] = ids
        lights["kind"] = kinds
        lights["dx"], lights["dy"], lights["dz"] = directions[:, 0], directions[:, 1], directions[:, 2]
        lights["excitance_w_m2"] = excitance
        lights["solid_angle_sr"] = solid_angle
        self.lights: np.ndarray = lights
        text = native.summary_json
        self.summary: dict = json.loads(text) if text else {}

    @classmethod
    def from_dir(cls, path: Union[str, os.PathLike]) -> "Sky":
        """Reads a sky folder written by ``skyleaf sky -o DIR`` (lights.csv, and
        sky.json when present). ValueError names the file and line of a bad file."""
        return cls(_skyleaf.read_sky_directory(os.fspath(path)))

    @property
    def directions(self) -> np.ndarray:
        """The lights' unit directions toward the light, an (n, 3) float64 array (ENU)."""
        return np.stack([self.lights["dx"], self.lights["dy"], self.lights["dz"]], axis=1)

    @property
    def relative(self) -> bool:
        """True in the paper's relative mode: excitances in units of Lz, no sun disk."""
        return bool(self._native.relative)

    @property
    def span_seconds(self) -> float:
        """Length of the time span the lights average, s (0: an instant or a fixed sun)."""
        return float(self._native.span_seconds)

    def write(self, directory: Union[str, os.PathLike], map_size: int = 512, format: str = "png") -> list:
        """Writes the folder ``skyleaf sky -o DIR`` writes (lights.csv, sky.json, sky maps
        as EXR and previews in ``format``: png, svg or pdf); returns the paths. Only for
        a sky made by skyleaf.sky(), not one read with from_dir(). A weather sky writes
        what ``skyleaf sky --weather FILE -o DIR`` writes: lights.csv, sky.json and
        steps.csv (``map_size`` and ``format`` unused)."""
        return list(self._native.write(os.fspath(directory), map_size, format))

    def __len__(self) -> int:
        return len(self.lights)

    def __repr__(self) -> str:
        kinds = {k: int(np.count_nonzero(self.lights["kind"] == k)) for k in ("sky", "sun", "ground")}
        return f"<skyleaf.Sky {len(self)} lights: {kinds['sky']} sky, {kinds['sun']} sun, {kinds['ground']} ground>"


def sky(
    lat: Optional[float] = None,
    lon: Optional[float] = None,
    elevation: Optional[float] = None,
    *,
    at: Optional[TimeLike] = None,
    span: Optional[Tuple[TimeLike, TimeLike]] = None,
    tz: Optional[str] = None,
    steps: Optional[int] = None,
    time_rule: Optional[str] = None,
    sun_zenith: Optional[float] = None,
    sun_azimuth: Optional[float] = None,
    model: Optional[str] = None,
    relative: bool = False,
    dhi: Optional[float] = None,
    dni: Optional[float] = None,
    lights: Optional[int] = None,
    excitance: Optional[str] = None,
    ground: Optional[str] = None,
    albedo: Optional[float] = None,
    sun_merge: Optional[float] = None,
    pressure: Optional[float] = None,
    temperature: Optional[float] = None,
    weather: Union[str, os.PathLike, None] = None,
    start: Optional[TimeLike] = None,
    end: Optional[TimeLike] = None,
    skip_missing: bool = False,
    interval: Optional[float] = None,
    interval_label: Optional[str] = None,
    decomposition: Optional[str] = None,
    year: Optional[int] = None,
) -> Sky:
    """Discretizes a sky into parallel lights, as ``skyleaf sky`` does with the same flags.

    Every argument left as None takes the command's default (Wageningen, the UTC day of
    2026-06-21, model cie:12, p = 256 lights, albedo 0.2, ...).

    Args:
        lat, lon: degrees north and east (--lat, --lon). elevation: metres (--elevation).
        at: one instant (--at), ISO 8601 text or datetime; UTC unless it carries an offset.
        span: (start, end) of a time span (--from, --to), averaged over ``steps`` steps.
        tz: IANA zone of ``at``/``span`` given without offset (--tz).
        time_rule: "midpoint" (default) or "left" (the paper's loop) (--time-rule).
        sun_zenith, sun_azimuth: a fixed sun, degrees (azimuth clockwise from north).
        model: "uniform", "paper-clear", "paper-overcast", "cie:1" ... "cie:15", ...
        relative: the paper's relative mode (Lz = 1, no sun disk).
        dhi, dni: measured diffuse horizontal / direct normal irradiance, W m-2.
        lights: p, the number of sky faces: 4, 16, 64, 256, ..., 65536 (--lights).
        excitance: "moment" (default), "corners" or "paper". ground: "physical",
            "paper" or "none". albedo: ground albedo in [0, 1]. sun_merge: degrees.
        pressure (mbar), temperature (degrees C): for refraction.
        start, end: the same as ``span=(start, end)``.

    With ``weather`` (an EPW file, or a CSV table time,ghi,dni,dhi that needs ``lat``
    and ``lon``): the cumulative sky of that file's steps, what ``skyleaf sky --weather
    FILE`` writes (docs/weather.md): each step's sky (Perez all-weather by default) on
    one set of p faces, the lights' excitances the means over the steps, each step's sun
    a light weighted by its share (merged within ``sun_merge``, default 0.25 degrees),
    the ground a lower hemisphere (``ground="hemisphere"``). ``span``/``start``/``end``
    window the steps (those overlapping [start, end); default the whole file) and ``at``
    takes the one step holding that instant (a boundary belongs to the later step).
    ``skip_missing``, ``interval``, ``interval_label``, ``decomposition`` and ``year`` are
    the command's weather flags. The place, times and irradiances come from the file:
    ``dhi``, ``dni``, ``steps``, ``time_rule``, a fixed sun, ``relative``, ``excitance``,
    ``pressure`` and ``temperature`` are refused, and ``lat``, ``lon``, ``elevation``
    with an EPW file. ``summary`` is the folder's sky.json and ``span_seconds`` the
    steps' total length (the lights are means over it); write() writes lights.csv,
    sky.json and steps.csv. For the light of each step, see skyleaf.score_weather().

    Raises:
        ValueError: any input the command would refuse, with its message.
    """
    if start is not None or end is not None:
        if span is not None:
            raise ValueError("give span=(start, end) or start= and end=, not both")
        span = (start, end)
    if weather is not None:
        return _weather_sky(weather, locals())
    _weather.refuse_weather_only(locals())
    kwargs = dict(lat=lat, lon=lon, elevation=elevation, pressure=pressure, temperature=temperature,
                  at=_iso(at), tz=tz, steps=steps, time_rule=time_rule, sun_zenith=sun_zenith,
                  sun_azimuth=sun_azimuth, model=model, relative=relative, dhi=dhi, dni=dni, lights=lights,
                  excitance=excitance, ground=ground, albedo=albedo, sun_merge=sun_merge)
    if span is not None:
        if isinstance(span, (str, bytes)) or len(span) != 2:
            raise ValueError("span is a (start, end) pair of times")
        kwargs["start"], kwargs["end"] = _iso(span[0]), _iso(span[1])
        kwargs = {k: v for k, v in kwargs.items() if not (k in ("start", "end") and v is None)}
    return Sky(_skyleaf.make_sky(**{k: v for k, v in kwargs.items() if v is not None}))


def _weather_sky(weather, given: dict) -> Sky:
    _weather.refuse_weather_replaced(given)
    span = given["span"]
    start, end = (None, None)
    if span is not None:
        if isinstance(span, (str, bytes)) or len(span) != 2:
            raise ValueError("span is a (start, end) pair of times")
        start, end = span
    kwargs = _weather.weather_kwargs(
        weather, lat=given["lat"], lon=given["lon"], elevation=given["elevation"], tz=given["tz"], at=given["at"],
        start=start, end=end, skip_missing=given["skip_missing"], interval=given["interval"],
        interval_label=given["interval_label"], decomposition=given["decomposition"], year=given["year"],
        model=given["model"], lights=given["lights"], albedo=given["albedo"], ground=given["ground"],
        sun_merge=given["sun_merge"])
    return Sky(_skyleaf.weather_sky(**kwargs))
