"""Canopies from Python: a scene file with instances (Scene.from_scene_file) and a
periodic tile (periodic=True, plot=...), each equal to `skyleaf score --scene/--instances
/--periodic/--plot` bit for bit, under a sky and over weather."""
import csv
import json
import subprocess

import numpy as np
import pytest

import skyleaf
from test_score import csv_cell, read_binary_ply
from test_weather import EPW, KW, WINDOW

SKY_ARGS = ["--lat", "51.97", "--lon", "5.67", "--at", "2026-06-21T09:00:00Z", "-p", "64"]


def sky():
    return skyleaf.sky(lat=51.97, lon=5.67, at="2026-06-21T09:00:00Z", lights=64)


def leaf_rows(path):
    lines = [l for l in path.read_text().splitlines() if not l.startswith("#")]
    return list(csv.DictReader(lines))


def assert_equals_the_commands_files(r, out, stem):
    faces = read_binary_ply(out / f"{stem}.ply")["face"]
    assert len(faces) == len(r.triangles)
    for name in r.triangles.dtype.names:
        assert np.array_equal(faces[name], r.triangles[name]), name
    rows = leaf_rows(out / f"{stem}.leaves.csv")
    assert list(rows[0].keys()) == list(r.leaves.dtype.names)
    assert len(rows) == len(r.leaves)
    for row, leaf in zip(rows, r.leaves):
        for name in r.leaves.dtype.names:
            value = leaf[name]
            want = str(value) if name in ("mesh", "instance", "name", "leaf_id", "triangles", "closed_shell") \
                else csv_cell(value)
            assert row[name] == want, (name, row[name], value)
    summary = json.loads((out / f"{stem}.summary.json").read_text())
    assert summary["total"] == r.summary["total"]
    assert summary["counts"] == r.summary["counts"]
    assert summary.get("periodic") == r.summary.get("periodic")


@pytest.fixture
def field(tmp_path, maize):
    """Three copies of the maize in a row, 0.75 m apart, the middle one turned."""
    (tmp_path / "row.csv").write_text("x,y,rot_deg\n0,0,0\n0.75,0,90\n1.5,0,0\n")
    scene = tmp_path / "field.json"
    scene.write_text(json.dumps({"meshes": [{"path": str(maize), "name": "maize", "instances": "row.csv"}]}))
    return scene


@pytest.mark.parametrize("instances", [None, "1"])
def test_a_scene_file_with_instances_equals_the_command(cli, field, tmp_path, instances):
    out = tmp_path / "out"
    extra = ["--instances", instances] if instances else []
    subprocess.run([str(cli), "score", "--scene", str(field), *extra, *SKY_ARGS, "-m", "4", "-o", str(out), "-q"],
                   check=True)
    scene = skyleaf.Scene.from_scene_file(field, instances=instances)
    assert scene.instances == instances and not scene.periodic
    r = skyleaf.score(scene, sky(), samples=4)
    assert r.leaves.dtype.names[:3] == ("mesh", "instance", "leaf_id")
    assert set(r.leaves["instance"]) == ({0, 1, 2} if instances is None else {1})
    assert set(r.leaves["mesh"]) == {"maize"}
    assert_equals_the_commands_files(r, out, "field")


def test_a_periodic_tile_with_a_plot_equals_the_command(cli, maize, tmp_path):
    out = tmp_path / "out"
    subprocess.run([str(cli), "score", str(maize), "--periodic", "--plot", "0.75,0.6", *SKY_ARGS, "-o", str(out),
                    "-q"], check=True)
    scene = skyleaf.Scene.from_file(maize, periodic=True, plot=(0.75, 0.6))
    assert scene.periodic
    r = skyleaf.score(scene, sky())
    assert "periodic" in r.summary
    assert_equals_the_commands_files(r, out, "maize")
    # The neighbours' shade: the field gives every leaf at most what the plant alone gets.
    alone = skyleaf.score(skyleaf.Scene.from_file(maize), sky())
    assert r.leaves["flux_w"].sum() < alone.leaves["flux_w"].sum()


def test_a_periodic_scene_over_weather_equals_the_commands_weather_table(cli, field, tmp_path):
    if not EPW.exists():
        pytest.skip("no weather file")
    out = tmp_path / "out"
    subprocess.run([str(cli), "score", "--scene", str(field), "--periodic", "--plot", "2.25,0.6", "--weather",
                    str(EPW), *WINDOW, "-p", "16", "-o", str(out), "-q"], check=True)
    scene = skyleaf.Scene.from_scene_file(field, periodic=True, plot=(2.25, 0.6))
    r = skyleaf.score_weather(scene, EPW, lights=16, **KW)
    rows = leaf_rows(out / "field.weather.csv")
    assert list(rows[0])[:3] == ["mesh", "instance", "leaf_id"] == list(r.leaves.dtype.names[:3])
    assert len(rows) == len(r.leaves)
    for row, leaf in zip(rows, r.leaves):
        assert (row["mesh"], row["instance"], row["leaf_id"]) == (leaf["mesh"], str(leaf["instance"]),
                                                                   str(leaf["leaf_id"]))
        assert row["energy_mj"] == csv_cell(leaf["energy_j"] * 1e-6)
        assert row["mean_irradiance_w_m2"] == csv_cell(leaf["mean_irradiance_w_m2"])
    assert r.to_pandas().columns.names == ["mesh", "instance", "leaf_id"]


def test_canopy_scenes_refuse_what_the_command_refuses(maize, field):
    with pytest.raises(ValueError, match="--plot"):
        skyleaf.Scene.from_file(maize, plot=(1.0, 1.0))  # a plot without periodic
    with pytest.raises(ValueError, match="instance"):
        skyleaf.Scene.from_scene_file(field, instances="7")
    with pytest.raises(ValueError, match="plot is an"):
        skyleaf.Scene.from_file(maize, periodic=True, plot=1.0)
    tile = skyleaf.Scene.from_file(maize, periodic=True)
    with pytest.raises(ValueError, match="cannot be moved"):
        tile.update_vertices(tile.vertices)
    scene = skyleaf.Scene.from_scene_file(field)
    with pytest.raises(ValueError, match="cannot be moved"):
        scene.update_vertices(scene.vertices)


@pytest.mark.parametrize("optics", [False, True])
def test_a_ground_plane_equals_the_command(cli, maize, tmp_path, optics):
    out = tmp_path / "out"
    extra = []
    kwargs = {}
    if optics:
        path = tmp_path / "optics.csv"
        path.write_text("kind,band,leaves,side,reflectance,transmittance\nband,par,,,,\nsurface,par,.*,,typical,\n")
        extra = ["--optics", str(path), "--scatter-rays", "8"]
        kwargs = dict(optics=path, scatter_rays=8)
    subprocess.run([str(cli), "score", str(maize), *SKY_ARGS, "--ground-plane", "--ground-cells", "32", *extra,
                    "-o", str(out), "-q"], check=True)
    r = skyleaf.score(skyleaf.Scene.from_file(maize), sky(), ground_plane=True, ground_cells=32, **kwargs)
    assert_equals_the_commands_files(r, out, "maize")
    with pytest.raises(ValueError, match="--ground-cells"):
        skyleaf.score(skyleaf.Scene.from_file(maize), sky(), ground_plane=True, ground_cells=0)
