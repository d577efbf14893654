"""skyleaf.score(): analytic cases, moving vertices, threads, errors, and the command's
files reproduced from Python bit for bit."""
import csv
import json
import subprocess
import threading

import numpy as np
import pytest

import skyleaf

# A right triangle of area 0.5 m2 lying flat at height z, front face up.
FLAT = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], dtype=np.float64)


def zenith_sun(dni=800.0):
    """The sun straight overhead carrying `dni`, no diffuse sky and no ground light."""
    return skyleaf.sky(sun_zenith=0.0, dni=dni, dhi=0.0, ground="none", lights=4)


def test_a_flat_triangle_under_a_zenith_sun_gets_e_times_a():
    sky = zenith_sun(800.0)
    assert list(sky.lights["kind"]) == ["sun"]
    r = skyleaf.score(skyleaf.Scene(FLAT, [[0, 1, 2]], [0]), sky)
    assert r.front_w[0] == pytest.approx(800.0 * 0.5, rel=1e-12)
    assert r.back_w[0] == 0.0 and r.sky_w[0] == 0.0 and r.ground_w[0] == 0.0
    assert r.sun_w[0] == pytest.approx(400.0, rel=1e-12)
    assert r.triangles["irradiance_w_m2"][0] == pytest.approx(800.0, rel=1e-12)
    assert r.leaves["flux_w"][0] == pytest.approx(400.0, rel=1e-12)
    assert r.leaves["sunlit_fraction"][0] == 1.0
    # Turned upside down, the back face receives it instead.
    r = skyleaf.score(skyleaf.Scene(FLAT, [[0, 2, 1]], [0]), sky)
    assert r.back_w[0] == pytest.approx(400.0, rel=1e-12) and r.front_w[0] == 0.0
    # One-sided scoring then gives nothing.
    assert skyleaf.score(skyleaf.Scene(FLAT, [[0, 2, 1]], [0]), sky, sides="front").back_w[0] == 0.0


@pytest.mark.parametrize("refit", [False, True])
def test_moving_a_leaf_out_of_the_shadow_gives_the_lower_leaf_the_full_sun(refit):
    upper = FLAT * 2.0 - [0.5, 0.5, 0.0] + [0.0, 0.0, 1.0]  # covers the lower one, 1 m above
    vertices = np.vstack([FLAT, upper])
    scene = skyleaf.Scene(vertices, [[0, 1, 2], [3, 4, 5]], [0, 1], {0: "lower", 1: "upper"}, refit=refit)
    sky = zenith_sun(500.0)
    shaded = skyleaf.score(scene, sky)
    assert shaded.front_w[0] == 0.0
    assert shaded.front_w[1] == pytest.approx(500.0 * 2.0, rel=1e-12)
    moved = vertices.copy()
    moved[3:, 0] += 10.0  # the upper leaf 10 m east
    scene.update_vertices(moved)
    assert np.array_equal(scene.vertices, moved)
    lit = skyleaf.score(scene, sky)
    assert lit.front_w[0] == pytest.approx(500.0 * 0.5, rel=1e-12)
    assert lit.front_w[1] == pytest.approx(500.0 * 2.0, rel=1e-12)
    assert lit.leaves["sunlit_fraction"].tolist() == [1.0, 1.0]


def test_result_arrays_have_one_row_per_triangle_and_per_receiving_leaf(maize):
    scene = skyleaf.Scene.from_file(maize)
    r = skyleaf.score(scene, skyleaf.sky(at="2026-06-21T10:00:00Z", lights=16), receivers="leaf.*")
    n = len(scene.triangles)
    assert r.triangles.shape == (n,)
    assert r.triangles.dtype.names == ("flux_w", "irradiance_w_m2", "sunlit_fraction", "flux_sun_w", "flux_sky_w",
                                       "flux_ground_w", "flux_front_w", "flux_back_w", "receiver")
    assert all(r.triangles.dtype[k] == np.float64 for k in r.triangles.dtype.names)
    assert r.front_w.shape == (n,)
    np.testing.assert_array_equal(r.triangles["flux_w"], r.front_w + r.back_w)
    assert set(r.leaves["name"]) <= {nm for nm in scene.leaf_names if nm.startswith("leaf")}
    assert np.all(r.triangles["flux_w"][r.triangles["receiver"] == 0] == 0.0)
    assert r.leaves["leaf_id"].dtype == np.int64 and r.leaves["triangles"].dtype == np.int64
    df = r.to_pandas()
    assert list(df.columns) == list(r.leaves.dtype.names) and len(df) == len(r.leaves)
    assert r.summary["counts"]["triangles"] == n
    assert r.trace_seconds == r.summary["seconds"]["trace"] and r.trace_seconds > 0


def test_an_update_gives_what_a_new_scene_of_the_moved_vertices_gives_bit_for_bit(maize):
    grown = skyleaf.Scene.from_file(maize)
    v = grown.vertices
    moved = v * [1.1, 1.1, 1.2]
    grown.update_vertices(moved)
    sky = skyleaf.sky(at="2026-06-21T09:00:00Z", lights=64)
    a = skyleaf.score(grown, sky, samples=4)
    fresh = skyleaf.Scene(moved, grown.triangles, grown.leaf_ids[grown.triangle_leaf],
                          dict(zip(grown.leaf_ids.tolist(), grown.leaf_names)))
    b = skyleaf.score(fresh, sky, samples=4)
    assert np.array_equal(a.triangles, b.triangles)
    refit = skyleaf.Scene.from_file(maize, refit=True)
    refit.update_vertices(moved)
    c = skyleaf.score(refit, sky, samples=4)
    np.testing.assert_allclose(c.leaves["flux_w"], b.leaves["flux_w"], rtol=1e-6)


def test_scores_on_threads_equal_the_serial_one(maize):
    scene = skyleaf.Scene.from_file(maize)
    sky = skyleaf.sky(at="2026-06-21T15:00:00Z", lights=64)
    want = skyleaf.score(scene, sky)
    got = [None] * 3

    def run(i):
        got[i] = skyleaf.score(scene, sky)

    threads = [threading.Thread(target=run, args=(i,)) for i in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for g in got:
        assert np.array_equal(g.triangles, want.triangles)


@pytest.mark.parametrize("kwargs, message", [
    (dict(samples=3), "--samples 3 is not a square number"),
    (dict(sides="back"), "--sides 'back' must be two or front"),
    (dict(receivers="("), "not a valid regular expression"),
    (dict(receivers="stem_nothing"), "matches none of the"),
])
def test_bad_scoring_options_raise_value_error_with_the_commands_message(maize, kwargs, message):
    scene = skyleaf.Scene.from_file(maize)
    with pytest.raises(ValueError, match=message):
        skyleaf.score(scene, zenith_sun(), **kwargs)


def test_score_wants_a_scene_and_a_sky():
    with pytest.raises(TypeError):
        skyleaf.score("plant.obj", zenith_sun())


# ---- The command's files, read independently of the library ---------------------

def read_binary_ply(path):
    """The vertices and per-face records of a binary little-endian PLY of triangles."""
    data = path.read_bytes()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().splitlines()
    assert "format binary_little_endian 1.0" in header
    types = {"double": "<f8", "float": "<f4", "int": "<i4", "uchar": "u1", "uint": "<u4"}
    elements, current = [], None
    for line in header:
        words = line.split()
        if words[0] == "element":
            current = (words[1], int(words[2]), [])
            elements.append(current)
        elif words[0] == "property" and words[1] == "list":
            current[2].extend([(words[4] + "_count", types[words[2]]), (words[4], types[words[3]], (3,))])
        elif words[0] == "property":
            current[2].append((words[2], types[words[1]]))
    out, offset = {}, end
    for name, count, fields in elements:
        dtype = np.dtype(fields)
        out[name] = np.frombuffer(data, dtype=dtype, count=count, offset=offset)
        offset += dtype.itemsize * count
    assert offset == len(data)
    return out


def csv_cell(v):
    """A number as the command's tables write it (csv_number: %.9g, -0 as 0)."""
    return "%.9g" % (0.0 if v == 0.0 else v)


@pytest.mark.parametrize("inline", [False, True])
def test_python_equals_the_commands_files_for_the_same_inputs(cli, maize, tmp_path, inline):
    sky_args = ["--lat", "51.97", "--lon", "5.67", "--from", "2026-06-21T04:00:00Z", "--to",
                "2026-06-21T20:00:00Z", "--steps", "16", "-p", "64"]
    out = tmp_path / "out"
    if inline:
        subprocess.run([str(cli), "score", str(maize), *sky_args, "-m", "4", "-o", str(out), "-q"], check=True)
        sky = skyleaf.sky(lat=51.97, lon=5.67, span=("2026-06-21T04:00:00Z", "2026-06-21T20:00:00Z"), steps=16,
                          lights=64)
    else:
        subprocess.run([str(cli), "sky", *sky_args, "-o", str(tmp_path / "sky"), "-q"], check=True)
        subprocess.run([str(cli), "score", str(maize), "--sky", str(tmp_path / "sky"), "-m", "4", "-o", str(out),
                        "-q"], check=True)
        sky = skyleaf.Sky.from_dir(tmp_path / "sky")
    r = skyleaf.score(skyleaf.Scene.from_file(maize), sky, samples=4)

    # Per triangle: the PLY holds doubles, so every value is compared exactly.
    ply = read_binary_ply(out / "maize.ply")
    np.testing.assert_array_equal(ply["vertex"]["x"], skyleaf.Scene.from_file(maize).vertices[:, 0])
    faces = ply["face"]
    assert len(faces) == len(r.triangles)
    for name in r.triangles.dtype.names:
        assert np.array_equal(faces[name], r.triangles[name]), name

    # Per leaf: leaves.csv writes 9 significant digits; every cell matches Python's value
    # printed the same way, and the names, ids and counts exactly.
    lines = [l for l in (out / "maize.leaves.csv").read_text().splitlines() if not l.startswith("#")]
    rows = list(csv.DictReader(lines))
    assert list(rows[0].keys()) == list(r.leaves.dtype.names)
    assert len(rows) == len(r.leaves)
    for row, leaf in zip(rows, r.leaves):
        for name in r.leaves.dtype.names:
            value = leaf[name]
            want = str(value) if name in ("name", "leaf_id", "triangles", "closed_shell") else csv_cell(value)
            assert row[name] == want, (name, row[name], value)
        assert float(row["flux_w"]) == pytest.approx(leaf["flux_w"], rel=1e-8)

    # The summary: JSON numbers round-trip, so totals and counts are equal exactly.
    summary = json.loads((out / "maize.summary.json").read_text())
    assert summary["total"] == r.summary["total"]
    assert summary["counts"] == r.summary["counts"]
    assert summary["inputs"]["samples_per_triangle"] == r.summary["inputs"]["samples_per_triangle"] == 4
    assert "energy_j" in r.leaves.dtype.names


def test_penumbra_equals_the_command_and_refuses_what_it_refuses(cli, maize, tmp_path):
    sky_args = ["--lat", "51.97", "--lon", "5.67", "--at", "2026-06-21T10:00:00Z", "-p", "64"]
    out = tmp_path / "out"
    subprocess.run([str(cli), "score", str(maize), *sky_args, "--penumbra", "64", "-o", str(out), "-q"], check=True)
    sky = skyleaf.sky(lat=51.97, lon=5.67, at="2026-06-21T10:00:00Z", lights=64)
    scene = skyleaf.Scene.from_file(maize)
    r = skyleaf.score(scene, sky, penumbra=64)
    faces = read_binary_ply(out / "maize.ply")["face"]
    for name in r.triangles.dtype.names:
        assert np.array_equal(faces[name], r.triangles[name]), name
    # Fewer rays than tracing the 64 points everywhere, and not the centroid answer.
    full = skyleaf.score(scene, sky, samples=64)
    assert r.summary["counts"]["rays"] < full.summary["counts"]["rays"] / 4
    assert not np.array_equal(r.triangles["flux_sun_w"], skyleaf.score(scene, sky).triangles["flux_sun_w"])
    with pytest.raises(ValueError, match="--penumbra MAX chooses the sample points itself"):
        skyleaf.score(scene, sky, samples=4, penumbra=64)
    with pytest.raises(ValueError, match="--penumbra 5"):
        skyleaf.score(scene, sky, penumbra=5)
