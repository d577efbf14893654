#!/usr/bin/env python3
"""What the Python package costs beyond the ray tracing itself (issue #14: <= 5 ms a call).

A plant of ~10 000 triangles grows for STEPS steps (default 1 000): each step moves every
vertex (Scene.update_vertices: the BVH rebuilt, or refitted with --refit) and scores the
plant (skyleaf.score). Reported per call, in ms: score()'s wall time minus the trace time
the library measured (Result.trace_seconds), i.e. the bindings, the receivers, the leaf
table, the arrays and the summary (also as the calling thread's CPU time, which other
processes on a busy machine do not inflate); and update_vertices()'s wall time (the BVH
update), which is not in the overhead.

Measured 2026-12-22 (2-core Intel Xeon, load average ~2), 1 000 steps: score() beyond the
trace 2.38 ms median wall (max 5.0 ms), 2.36 ms CPU; update_vertices() 1.69 ms rebuilt;
the trace 12.2 ms. (2026-12-21 on a 2-core AMD EPYC: 3.7 ms, before the closed-shell
check's weld became a parallel sort.) The pytest suite runs this script for a few steps
(python/tests/test_overhead.py) so that it keeps working; its figures are read here.

    PYTHONPATH=build/python build/venv/bin/python bench/python_overhead.py [--steps N] [--refit]
"""
import argparse
import statistics
import time

import numpy as np

import skyleaf


def grass(leaves: int, segments: int):
    """Leaves as strips of 2 x segments triangles around the origin, each leaf one id."""
    rng = np.random.default_rng(7)
    vertices, triangles, ids = [], [], []
    for leaf in range(leaves):
        azimuth = rng.uniform(0, 2 * np.pi)
        base = rng.uniform(-0.2, 0.2, size=2)
        t = np.linspace(0.0, 1.0, segments + 1)
        along = np.stack([np.cos(azimuth) * 0.4 * t, np.sin(azimuth) * 0.4 * t, 0.8 * t - 0.3 * t * t], axis=1)
        side = 0.02 * np.array([-np.sin(azimuth), np.cos(azimuth), 0.0])
        first = sum(len(v) for v in vertices)
        strip = np.concatenate([along - side, along + side]) + [base[0], base[1], 0.05 * leaf / leaves]
        vertices.append(strip)
        for k in range(segments):
            a, b, c, d = first + k, first + k + 1, first + segments + 1 + k, first + segments + 2 + k
            triangles += [[a, b, d], [a, d, c]]
            ids += [leaf, leaf]
    return np.concatenate(vertices), np.array(triangles), np.array(ids)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=1000)
    parser.add_argument("--lights", type=int, default=16, help="sky faces p (the trace's cost, not the overhead's)")
    parser.add_argument("--refit", action="store_true", help="refit the BVH instead of rebuilding it")
    parser.add_argument("--json", action="store_true", help="also print the medians (ms) as one JSON line")
    args = parser.parse_args()

    vertices, triangles, ids = grass(leaves=100, segments=50)
    scene = skyleaf.Scene(vertices, triangles, ids, refit=args.refit)
    sky = skyleaf.sky(at="2026-06-21T10:00:00Z", lights=args.lights)
    overhead, overhead_cpu, update, trace, total = [], [], [], [], []
    for step in range(args.steps):
        grown = vertices * (1.0 + 0.0005 * step)
        t0 = time.perf_counter()
        scene.update_vertices(grown)
        t1, c1 = time.perf_counter(), time.thread_time()
        result = skyleaf.score(scene, sky)
        t2, c2 = time.perf_counter(), time.thread_time()
        update.append(t1 - t0)
        trace.append(result.trace_seconds)
        overhead.append((t2 - t1) - result.trace_seconds)
        # The calling thread works through the trace with TBB's workers, so its CPU time
        # less the trace's wall time is the work beyond the trace whatever else runs.
        overhead_cpu.append((c2 - c1) - result.trace_seconds)
        total.append(t2 - t0)
    ms = lambda xs: 1e3 * statistics.median(xs)
    mean = lambda xs: 1e3 * statistics.fmean(xs)
    print(f"skyleaf {skyleaf.__version__}: {len(triangles)} triangles, {len(sky)} lights, {args.steps} steps, "
          f"BVH {'refitted' if args.refit else 'rebuilt'} each step")
    print(f"  score() beyond the trace: median {ms(overhead):.3f} ms, mean {mean(overhead):.3f} ms, "
          f"max {1e3 * max(overhead):.3f} ms")
    print(f"  the same, calling thread's CPU: median {ms(overhead_cpu):.3f} ms (what a quiet machine's wall time would be)")
    print(f"  update_vertices():        median {ms(update):.3f} ms, mean {mean(update):.3f} ms")
    print(f"  trace:                    median {ms(trace):.3f} ms;  whole step median {ms(total):.3f} ms")
    if args.json:
        import json
        print(json.dumps({"steps": args.steps, "triangles": len(triangles), "overhead_ms": ms(overhead),
                          "overhead_cpu_ms": ms(overhead_cpu), "update_ms": ms(update), "trace_ms": ms(trace),
                          "step_ms": ms(total)}))


if __name__ == "__main__":
    main()
