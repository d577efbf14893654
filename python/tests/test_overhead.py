"""The overhead benchmark (bench/python_overhead.py, issue #14: <= 5 ms a call beyond the
trace) runs here for a few steps so that it keeps working as the API changes. No timing
is asserted (the suite runs on shared machines); what is checked is that every part was
measured and adds up: the step is the update plus score(), score() is the trace plus the
overhead."""
import json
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
    for key in ("overhead_ms", "overhead_cpu_ms", "update_ms", "trace_ms", "step_ms"):
        assert 0.0 < m[key] < 60_000.0, key
    # Medians of sums are not sums of medians; a step still holds its update and its trace.
    assert m["step_ms"] >= m["trace_ms"] and m["step_ms"] >= m["update_ms"]
