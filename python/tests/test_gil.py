"""The GIL is released while skyleaf traces: a Python thread keeps running during score(),
score_weather(), Scene() and sky().

The switch interval is raised to 100 s for the test, so a thread holding the GIL is never
asked to give it up: if a call held the GIL throughout, the counting thread could not
run at all while it ran (the count before and after would be equal). The counting thread
gives the GIL back at every step (time.sleep(0)), so the caller gets it again at once
when the call returns."""
import sys
import threading
import time

import numpy as np
import pytest

import skyleaf
from test_weather import EPW, KW


def generated_plant(triangles=20_000, seed=1):
    """Random small triangles in a 1 m box: a plant big enough that tracing takes a while."""
    rng = np.random.default_rng(seed)
    centres = rng.uniform([-0.5, -0.5, 0.0], [0.5, 0.5, 1.0], size=(triangles, 3))
    corners = centres[:, None, :] + rng.normal(scale=0.01, size=(triangles, 3, 3))
    return corners.reshape(-1, 3), np.arange(3 * triangles).reshape(-1, 3), np.arange(triangles) // 100


def count_during(call):
    """How far a counting thread got while `call()` ran, and its result."""
    count = [0]
    stop = threading.Event()

    def counter():
        while not stop.is_set():
            count[0] += 1
            time.sleep(0)  # gives the GIL back each step

    old = sys.getswitchinterval()
    sys.setswitchinterval(100.0)
    thread = threading.Thread(target=counter)
    try:
        thread.start()
        before = count[0]
        result = call()
        after = count[0]
    finally:
        stop.set()
        thread.join()
        sys.setswitchinterval(old)
    return after - before, result


@pytest.fixture(scope="module")
def plant():
    return generated_plant()


def test_the_count_stands_still_while_a_call_holds_the_gil():
    # The control: pure Python holds the GIL, so the counter cannot move; were the
    # switch interval not raised, it would.
    progress, total = count_during(lambda: sum(i * i for i in range(2_000_000)))
    assert total > 0 and progress == 0


def test_a_thread_runs_while_score_traces(plant):
    scene = skyleaf.Scene(*plant)
    sky = skyleaf.sky(at="2026-06-21T10:00:00Z", lights=64)
    progress, result = count_during(lambda: skyleaf.score(scene, sky))
    assert result.trace_seconds > 0 and progress > 0


def test_a_thread_runs_while_a_scene_is_built_and_a_sky_made(plant):
    progress, scene = count_during(lambda: skyleaf.Scene(*plant))
    assert len(scene.triangles) == len(plant[1]) and progress > 0
    progress, sky = count_during(lambda: skyleaf.sky(span=("2026-06-21T04:00:00Z", "2026-06-21T20:00:00Z"),
                                                       steps=400, lights=4096))
    assert len(sky) > 4096 and progress > 0


@pytest.mark.skipif(not EPW.exists(), reason="no weather file")
def test_a_thread_runs_while_score_weather_traces(plant):
    scene = skyleaf.Scene(*plant)
    day = dict(KW, end="2026-06-02T00:00:00Z")
    progress, result = count_during(lambda: skyleaf.score_weather(scene, EPW, lights=16, **day))
    assert result.sun.shape[0] == 24 and progress > 0
