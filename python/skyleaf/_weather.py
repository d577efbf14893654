"""skyleaf.score_weather() and WeatherResult: a plant's light per leaf and weather step,
as numpy arrays (what ``skyleaf score PLANT --weather FILE`` writes), and the weather
keywords skyleaf.sky(weather=...) shares."""
from __future__ import annotations

import datetime as _dt
import json
import os
from typing import Any, Dict, List, Optional, Tuple, Union

import numpy as np

from . import _skyleaf
from ._scene import Scene

PathLike = Union[str, os.PathLike]
TimeLike = Union[str, _dt.datetime]

#: Arguments of skyleaf.sky() that a weather file replaces, by the command's flag: the
#: weather gives the place (EPW), the times and the irradiances.
WEATHER_REPLACES = {
    "pressure": "--pressure", "temperature": "--temperature", "steps": "--steps", "time_rule": "--time-rule",
    "sun_zenith": "--sun-zenith", "sun_azimuth": "--sun-azimuth", "relative": "--relative", "dhi": "--dhi",
    "dni": "--dni", "excitance": "--excitance",
}

#: Weather-only arguments, by the command's flag.
WEATHER_ONLY = {
    "skip_missing": "--skip-missing", "interval": "--interval", "interval_label": "--interval-label",
    "decomposition": "--decomposition", "year": "--year",
}


def _iso(t: Optional[TimeLike]) -> str:
    if t is None:
        return ""
    if isinstance(t, str):
        return t
    if isinstance(t, _dt.datetime):
        return t.isoformat()
    raise TypeError(f"a time is an ISO 8601 str or a datetime, not {type(t).__name__}")


def _given_flags(given: Dict[str, Any], flags: Dict[str, str]) -> List[str]:
    """The command's flags of the arguments in ``given`` that are set (not None or False)."""
    return [flag for name, flag in flags.items() if given.get(name) is not None and given.get(name) is not False]


def refuse_weather_replaced(given: Dict[str, Any]) -> None:
    """ValueError, with the command's message, for a sky argument a weather file replaces."""
    _skyleaf.refuse_flags_weather_gives(_given_flags(given, WEATHER_REPLACES))


def refuse_weather_only(given: Dict[str, Any]) -> None:
    """ValueError, with the command's message, for a weather-only argument without a weather file."""
    _skyleaf.refuse_weather_only_flags(_given_flags(given, WEATHER_ONLY))


def weather_kwargs(weather: PathLike, *, lat=None, lon=None, elevation=None, tz=None, at=None, start=None, end=None,
                   skip_missing=False, interval=None, interval_label=None, decomposition=None, year=None, model=None,
                   lights=None, albedo=None, ground=None, sun_merge=None) -> Dict[str, Any]:
    """The native weather keywords (None: not given, the command's default)."""
    return dict(weather=os.fspath(weather), lat=lat, lon=lon, elevation=elevation, tz=tz or "", at=_iso(at),
                start=_iso(start), end=_iso(end), skip_missing=bool(skip_missing),
                interval=None if interval is None else float(interval), interval_label=interval_label,
                decomposition=decomposition, year=None if year is None else int(year), model=model,
                lights=None if lights is None else int(lights), albedo=None if albedo is None else float(albedo),
                ground=ground, sun_merge=None if sun_merge is None else float(sun_merge))


def _datetimes(seconds: np.ndarray) -> np.ndarray:
    """UTC seconds since 1970 as datetime64[ms] (a step's middle can fall on a half second)."""
    return np.round(seconds * 1000.0).astype(np.int64).astype("datetime64[ms]")


#: Per quantity: the leaf totals' column stem and unit, and the mean irradiance's column.
_TOTALS = {
    "shortwave": ("energy", "_j", "mean_irradiance_w_m2"),
    "par": ("par_energy", "_j", "mean_par_irradiance_w_m2"),
    "ppfd": ("photons", "_umol", "mean_ppfd_umol_m2_s"),
}


class WeatherResult:
    """One plant over a run of weather steps (what ``skyleaf score --weather`` writes).

    Per step and receiving leaf, (steps, leaves) float64 arrays in ``quantity``
    ("shortwave": W; "par": W of PAR; "ppfd": umol s-1), each the mean over the step:

    Attributes:
        sun, sky, ground: the leaf's direct beam, diffuse sky light and ground light
            (the time series' flux_sun_w, flux_sky_w, flux_ground_w, or their par_ /
            photon_ forms).
        irradiance: (sun + sky + ground) / one-sided leaf area (W m-2, or umol m-2 s-1).
        times: datetime64[ms] (steps,), the middle of each step (UTC), where the sun of
            the step is placed unless it is moved into the sunlit part of the hour.
        time_bounds: datetime64[ms] (steps, 2), each step's [start, end).
        time_s: the middles as float64 seconds since 1970 (the time series' ``time``).
        steps: structured array per step: ghi_w_m2, dni_w_m2, dhi_w_m2 (the file's),
            sun_zenith_deg, sun_azimuth_deg (where the sun was placed), sun_placement
            (0 up at mid-step, 1 moved into the sunlit part, 2 below all step, 3 dark),
            par_per_shortwave_sun / _sky / _ground (Spitters et al. 1986).
        leaves: structured array per receiving leaf, in the columns' order: (for a
            scene file: mesh, instance), leaf_id, name, triangles, area_m2, the totals
            over the run (weather.csv's, in J or umol rather than MJ or mol: energy_j,
            energy_sun_j, energy_sky_j, energy_ground_j for shortwave; par_energy_*_j;
            photons_*_umol) and the mean irradiance.
        summary: the weather.json content as a dict.
        quantity: "shortwave", "par" or "ppfd".
    """

    def __init__(self, native: Dict[str, Any]):
        self.quantity: str = native["quantity"]
        self.sun: np.ndarray = native["sun"]
        self.sky: np.ndarray = native["sky"]
        self.ground: np.ndarray = native["ground"]
        self.irradiance: np.ndarray = native["irradiance"]
        self.time_s: np.ndarray = native["time_s"]
        self.times: np.ndarray = _datetimes(native["time_s"])
        self.time_bounds: np.ndarray = _datetimes(native["time_bounds_s"])
        step_names = ("ghi_w_m2", "dni_w_m2", "dhi_w_m2", "sun_zenith_deg", "sun_azimuth_deg", "sun_placement",
                      "par_per_shortwave_sun", "par_per_shortwave_sky", "par_per_shortwave_ground")
        self.steps: np.ndarray = np.empty(len(self.time_s), dtype=[(n, native[n].dtype) for n in step_names])
        for n in step_names:
            self.steps[n] = native[n]
        stem, unit, mean = _TOTALS[self.quantity]
        sun, sky, ground = native["total_sun"], native["total_sky"], native["total_ground"]
        total = sun + sky + ground
        seconds = 0.0
        for start, end in native["time_bounds_s"]:  # in step order, as weather.csv sums them
            seconds += end - start
        area = native["area_m2"]
        with np.errstate(divide="ignore", invalid="ignore"):
            mean_values = np.where((area > 0) & (seconds > 0), total / np.where(area > 0, area, 1.0) / (seconds or 1.0), 0.0)
        columns = []
        if "mesh" in native:
            names = native["mesh_names"]
            columns += [("mesh", np.array([names[i] for i in native["mesh"]], dtype=object)),
                        ("instance", native["instance"])]
        columns += [("leaf_id", native["leaf_id"]), ("name", np.array(native["name"], dtype=object)),
                    ("triangles", native["triangles"]), ("area_m2", area), (stem + unit, total),
                    (stem + "_sun" + unit, sun), (stem + "_sky" + unit, sky), (stem + "_ground" + unit, ground),
                    (mean, mean_values)]
        self.leaves: np.ndarray = np.empty(len(area), dtype=[(n, v.dtype) for n, v in columns])
        for n, v in columns:
            self.leaves[n] = v
        self.summary: dict = json.loads(native["summary_json"])

    @property
    def total(self) -> np.ndarray:
        """sun + sky + ground per step and leaf, (steps, leaves)."""
        return self.sun + self.sky + self.ground

    @property
    def step_seconds(self) -> np.ndarray:
        """Each step's length, s (steps,): a step's energy is its flux times this."""
        return (self.time_bounds[:, 1] - self.time_bounds[:, 0]) / np.timedelta64(1, "s")

    def to_pandas(self, part: str = "total"):
        """One part ("total", "sun", "sky", "ground" or "irradiance") as a DataFrame:
        index the step middles, one column per leaf (its leaf_id; (mesh, instance,
        leaf_id) for a scene file). pandas is imported only here."""
        import pandas as pd

        if part not in ("total", "sun", "sky", "ground", "irradiance"):
            raise ValueError(f"part is total, sun, sky, ground or irradiance, not {part!r}")
        values = self.total if part == "total" else getattr(self, part)
        if "mesh" in self.leaves.dtype.names:
            columns = pd.MultiIndex.from_arrays([self.leaves["mesh"], self.leaves["instance"], self.leaves["leaf_id"]],
                                                names=["mesh", "instance", "leaf_id"])
        else:
            columns = pd.Index(self.leaves["leaf_id"], name="leaf_id")
        return pd.DataFrame(values, index=pd.DatetimeIndex(self.times, name="time"), columns=columns)

    def __repr__(self) -> str:
        return f"<skyleaf.WeatherResult {self.sun.shape[0]} steps x {self.sun.shape[1]} leaves, {self.quantity}>"


def score_weather(scene: Scene, weather: PathLike, *, start: Optional[TimeLike] = None, end: Optional[TimeLike] = None,
                  at: Optional[TimeLike] = None, tz: Optional[str] = None, quantity: str = "shortwave",
                  samples: int = 1, sides: str = "two", receivers: Optional[str] = None, model: Optional[str] = None,
                  lights: Optional[int] = None, albedo: Optional[float] = None, ground: Optional[str] = None,
                  sun_merge: Optional[float] = None, lat: Optional[float] = None, lon: Optional[float] = None,
                  elevation: Optional[float] = None, skip_missing: bool = False, interval: Optional[float] = None,
                  interval_label: Optional[str] = None, decomposition: Optional[str] = None,
                  year: Optional[int] = None) -> WeatherResult:
    """Scores ``scene`` over the steps of a weather file, as ``skyleaf score PLANT
    --weather FILE`` does with the same flags (docs/weather.md), and returns each
    receiving leaf's light at every step as arrays.

    The geometry is traced once against the p sky faces and the ground (daylight
    coefficients) and once per cluster of suns; each step is then a product, so a year
    costs little more than a day. Every step's sky is the Perez all-weather sky of its
    GHI, DNI and DHI (``model`` to change it).

    Args:
        weather: an EPW file (it gives the place), or a CSV table time,ghi,dni,dhi (any
            of the three; needs ``lat`` and ``lon``).
        start, end: the window (--from, --to): the steps overlapping [start, end);
            None: the file's start, end. ``at``: the one step holding that instant.
        tz: IANA zone of start/end/at given without offset (and of a CSV's times).
        quantity: "shortwave" (W), "par" (W of PAR) or "ppfd" (umol s-1) (--quantity).
        samples, sides, receivers: as in skyleaf.score().
        model: the sky model (default "perez"); lights: p (default 256); albedo;
            ground: the ground rule (default "hemisphere"); sun_merge: degrees
            (default 1.5, the weather run's own).
        lat, lon, elevation, interval, interval_label, decomposition: CSV weather only.
        skip_missing: leave out rows with a missing irradiance instead of refusing.
        year: place every row in this calendar year (typical-year files).

    The GIL is released while tracing. Results equal the command's files bit for bit.

    Raises:
        ValueError: what the command refuses, with its message (a flag that does not go
            with an EPW file, a window no step lies in, a bad quantity, ...).
    """
    if not isinstance(scene, Scene):
        raise TypeError(f"scene must be a skyleaf.Scene, not {type(scene).__name__}")
    kwargs = weather_kwargs(weather, lat=lat, lon=lon, elevation=elevation, tz=tz, at=at, start=start, end=end,
                            skip_missing=skip_missing, interval=interval, interval_label=interval_label,
                            decomposition=decomposition, year=year, model=model, lights=lights, albedo=albedo,
                            ground=ground, sun_merge=sun_merge)
    return WeatherResult(_skyleaf.score_weather(scene._native, **kwargs, quantity=quantity, samples=int(samples),
                                                sides=sides, receivers=receivers or ""))
