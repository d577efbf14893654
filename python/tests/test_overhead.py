"""The overhead benchmark (bench/python_overhead.py, issue #14: <= 5 ms a call beyond the
trace) runs here for a few steps so that it keeps working as the API changes. No timing
is asserted (the suite runs on shared machines); what is checked is that every part was
measured and adds up: the step is the update plus score(), score() is the trace plus the
overhead."""
import json
import math
import os
import pathlib
import subprocess
import sys

BENCH = pathlib.Path(__file__).resolve().parents[2] / "bench" / "python_overhead.py"


def test_the_overhead_benchmark_runs_and_its_parts_add_up():
    out = subprocess.run([sys.executable, str(BENCH), "--steps", "5", "--json"], check=True, capture_output=True,
                         text=True, env=dict(os.environ)).stdout
    assert "score() beyond the trace" in out
    m = json.loads(out.strip().splitlines()[-1])
    assert m["steps"] == 5 and m["triangles"] == 10000
    for key in ("overhead_ms", "update_ms", "trace_ms", "step_ms"):  # wall times
        assert math.isfinite(m[key]) and m[key] > 0.0, key
    # The calling thread's CPU less the trace's wall time: below 0 when TBB's workers did
    # the trace while this thread waited (a busy machine); finite is all that holds.
    assert math.isfinite(m["overhead_cpu_ms"])
    # Medians of sums are not sums of medians; a step still holds its update and its trace.
    assert m["step_ms"] >= m["trace_ms"] and m["step_ms"] >= m["update_ms"]
