"""skyleaf: how much light every leaf of a plant receives, from Python.

numpy in, numpy out; the same library and the same numbers as the ``skyleaf`` command::

    import skyleaf
    sky = skyleaf.sky(lat=51.97, lon=5.67, at="2026-06-21T12:00:00Z", lights=256)
    plant = skyleaf.Scene.from_file("data/plants/maize.obj")
    result = skyleaf.score(plant, sky, samples=4)
    print(result.to_pandas()[["name", "flux_w", "irradiance_w_m2"]])

Frame: ENU metres (x east, y north, z up); light directions point toward the light.
Bad input raises ValueError with the command's message; I/O failures raise OSError.
"""
from ._skyleaf import __version__
from ._sky import Sky, sky
from ._scene import Scene
from ._score import Result, score
from ._weather import WeatherResult, score_weather
from . import caribu

__all__ = ["Sky", "sky", "Scene", "Result", "score", "WeatherResult", "score_weather", "caribu", "__version__"]
