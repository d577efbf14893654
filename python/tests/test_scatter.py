"""skyleaf.score(optics=...): the command's scattering files reproduced from Python, the
energy balance, black leaves giving the direct light, and the command's refusals."""
import csv
import json
import subprocess

import numpy as np
import pytest

import skyleaf
from test_score import csv_cell, read_binary_ply

# Typical leaves in PAR, NIR, red and far-red (docs/scattering.md's measured run).
TYPICAL = """kind,band,leaves,side,reflectance,transmittance
band,par,,,,
band,nir,,,,
band,red,,,,
band,far-red,,,,
surface,par,.*,,typical,
surface,nir,.*,,typical,
surface,red,.*,,typical,
surface,far-red,.*,,typical,
"""

# Black leaves: nothing is reflected or transmitted.
BLACK = """kind,band,leaves,side,reflectance,transmittance
band,par,,,,
surface,par,.*,both,0,0
"""

SKY_ARGS = ["--lat", "51.97", "--lon", "5.67", "--at", "2026-06-21T10:00:00Z", "-p", "16"]


def sky():
    return skyleaf.sky(lat=51.97, lon=5.67, at="2026-06-21T10:00:00Z", lights=16)


def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_python_equals_the_commands_scattering_files(cli, maize, tmp_path):
    optics = write(tmp_path, "optics.csv", TYPICAL)
    out = tmp_path / "out"
    subprocess.run([str(cli), "score", str(maize), *SKY_ARGS, "--optics", str(optics), "--scatter-rays", "16",
                    "--bounces", "40", "-o", str(out), "-q"], check=True)
    r = skyleaf.score(skyleaf.Scene.from_file(maize), sky(), optics=optics, scatter_rays=16, bounces=40)

    # Per triangle: the PLY's doubles, the per-band absorbed among them, exactly.
    faces = read_binary_ply(out / "maize.ply")["face"]
    assert set(r.triangles.dtype.names) <= set(faces.dtype.names)
    assert len(faces) == len(r.triangles)
    for band in ("par", "nir", "red", "far_red"):
        assert f"{band}_absorbed_w" in r.triangles.dtype.names
    for name in r.triangles.dtype.names:
        assert np.array_equal(faces[name], r.triangles[name]), name

    # Per leaf: every cell of leaves.csv (%.9g) and the same column names in order.
    lines = [l for l in (out / "maize.leaves.csv").read_text().splitlines() if not l.startswith("#")]
    rows = list(csv.DictReader(lines))
    assert list(rows[0].keys()) == list(r.leaves.dtype.names)
    assert "par_absorbed_umol_s" in rows[0] and "red_far_red" in rows[0] and "far_red_scattered_w" in rows[0]
    assert len(rows) == len(r.leaves)
    for row, leaf in zip(rows, r.leaves):
        for name in r.leaves.dtype.names:
            value = leaf[name]
            if name in ("name", "leaf_id", "triangles", "closed_shell"):
                want = str(value)
            else:
                want = "" if value is None else csv_cell(value)
            assert row[name] == want, (name, row[name], value)

    # The summary's scattering block: JSON numbers round-trip, so equal exactly.
    summary = json.loads((out / "maize.summary.json").read_text())
    cli_scattering, py_scattering = summary["scattering"], r.summary["scattering"]
    for k in ("trace_seconds",):
        cli_scattering.pop(k), py_scattering.pop(k)
    for b in list(cli_scattering["bands"]):
        cli_scattering["bands"][b].pop("seconds"), py_scattering["bands"][b].pop("seconds")
    assert cli_scattering == py_scattering
    assert py_scattering["rays_per_face"] == 16 and py_scattering["max_bounces"] == 40
    assert summary["optics"]["bands"] == r.summary["optics"]["bands"]


def test_the_energy_balance_holds_for_every_band(maize, tmp_path):
    optics = write(tmp_path, "optics.csv", TYPICAL)
    r = skyleaf.score(skyleaf.Scene.from_file(maize), sky(), optics=optics, scatter_rays=8)
    bands = r.summary["scattering"]["bands"]
    assert list(bands) == ["par", "nir", "red", "far-red"]
    for name, band in bands.items():
        e = band["energy"]
        assert abs(e["balance_error"]) <= 1e-6, name
        out = (e["absorbed_leaves_w"] + e["absorbed_other_w"] + e["absorbed_ground_w"] + e["escaped_sky_w"]
                + e["in_flight_w"])
        assert out == pytest.approx(e["incident_w"], rel=1e-6), name
        # The leaves of the table absorb what the summary counts for the receiving leaves.
        column = name.replace("-", "_") + "_absorbed_w"
        assert r.leaves[column].sum() == pytest.approx(e["absorbed_leaves_w"], rel=1e-9), name
    # Scattering adds light: NIR leaves (ρ, τ ≈ 0.45) gain more than PAR ones.
    par = r.leaves["par_scattered_w"].sum() / r.leaves["par_incident_w"].sum()
    nir = r.leaves["nir_scattered_w"].sum() / r.leaves["nir_incident_w"].sum()
    assert 0.0 < par < nir < 1.0


def test_black_leaves_give_exactly_the_direct_light(maize, tmp_path):
    optics = write(tmp_path, "black.csv", BLACK)
    scene = skyleaf.Scene.from_file(maize)
    direct = skyleaf.score(scene, sky())
    black = skyleaf.score(scene, sky(), optics=optics)
    for name in direct.triangles.dtype.names:
        assert np.array_equal(direct.triangles[name], black.triangles[name]), name
    for name in direct.leaves.dtype.names:
        assert np.array_equal(direct.leaves[name], black.leaves[name]), name
    share = black.summary["scattering"]["bands"]["par"]["share"]
    assert np.all(black.leaves["par_scattered_w"] == 0.0)
    assert np.all(black.leaves["par_scattered_error_w"] == 0.0)
    np.testing.assert_array_equal(black.leaves["par_incident_w"], black.leaves["par_absorbed_w"])
    np.testing.assert_allclose(black.leaves["par_absorbed_w"], share * direct.leaves["flux_w"], rtol=1e-12, atol=0)
    np.testing.assert_allclose(black.triangles["par_absorbed_w"], share * direct.triangles["flux_w"], rtol=1e-12,
                               atol=0)
    np.testing.assert_array_equal(black.leaves["par_direct_sun_w"], share * direct.leaves["flux_sun_w"])


def test_without_optics_nothing_changes(maize):
    r = skyleaf.score(skyleaf.Scene.from_file(maize), sky())
    assert "scattering" not in r.summary and "optics" not in r.summary
    assert not any(n.startswith("par_") for n in r.leaves.dtype.names + r.triangles.dtype.names)


@pytest.mark.parametrize("text, where", [
    ("kind,band,leaves,side,reflectance,transmittance\nband,par,,,,\nsurface,par,.*,both,0.6,0.5\n", ":3:"),
    ("kind,band,leaves,side,reflectance,transmittance\nband,par,,,,\nbogus,par,.*,both,0.1,0.1\n", ":3"),
])
def test_a_bad_optics_file_raises_value_error_naming_the_file_and_line(maize, tmp_path, text, where):
    optics = write(tmp_path, "bad_optics.csv", text)
    with pytest.raises(ValueError, match="bad_optics.csv" + where):
        skyleaf.score(skyleaf.Scene.from_file(maize), sky(), optics=optics)


def test_the_commands_refusals(maize, tmp_path):
    scene = skyleaf.Scene.from_file(maize)
    with pytest.raises(ValueError, match="--bounces sets the scattering: it needs --optics FILE"):
        skyleaf.score(scene, sky(), bounces=3)
    with pytest.raises(ValueError, match="--scatter-rays sets the scattering"):
        skyleaf.score(scene, sky(), scatter_rays=3)
    with pytest.raises(ValueError, match="--optics: file '.*nowhere.csv' does not exist"):
        skyleaf.score(scene, sky(), optics=tmp_path / "nowhere.csv")
    optics = write(tmp_path, "optics.csv", TYPICAL)
    with pytest.raises(ValueError, match="--scatter-rays 0"):
        skyleaf.score(scene, sky(), optics=optics, scatter_rays=0)
    with pytest.raises(ValueError, match="--scatter-tol"):
        skyleaf.score(scene, sky(), optics=optics, scatter_tol=1.5)


# A leaf under a black cover, with the sun at the zenith and no sky or ground light:
# neither red nor far-red reaches it, directly or scattered.
DARK_OPTICS = """kind,band,leaves,side,reflectance,transmittance
band,red,,,,
band,far-red,,,,
surface,red,cover,both,0,0
surface,far-red,cover,both,0,0
surface,red,lit,both,typical,
surface,far-red,lit,both,typical,
surface,red,dark,both,typical,
surface,far-red,dark,both,typical,
"""


def test_red_far_red_is_none_where_no_far_red_arrives_as_the_command_leaves_its_cell_empty(cli, tmp_path):
    flat = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], dtype=np.float64)
    cover = flat * 4.0 - [1.5, 1.5, 0.0] + [0.0, 0.0, 0.5]  # 0.5 m above the dark leaf, past its edges
    lit = flat + [20.0, 0.0, 0.0]  # far off, in the sun
    vertices = np.vstack([flat, cover, lit])
    triangles = [[0, 1, 2], [3, 4, 5], [6, 7, 8]]
    names = {0: "dark", 1: "cover", 2: "lit"}
    scene = skyleaf.Scene(vertices, triangles, [0, 1, 2], names)
    optics = write(tmp_path, "optics.csv", DARK_OPTICS)
    sky = skyleaf.sky(sun_zenith=0.0, dni=800.0, dhi=0.0, ground="none", lights=4)
    r = skyleaf.score(scene, sky, optics=optics, receivers="dark|lit")
    ratio = dict(zip(r.leaves["name"], r.leaves["red_far_red"]))
    assert r.leaves.dtype["red_far_red"] == object  # whatever the plant
    assert ratio["dark"] is None
    assert isinstance(ratio["lit"], float) and np.isfinite(ratio["lit"]) and ratio["lit"] > 0
    # No NaN or Inf anywhere in the numeric columns.
    for name in r.leaves.dtype.names:
        if name not in ("name", "red_far_red"):
            assert np.all(np.isfinite(r.leaves[name].astype(np.float64))), name
    assert r.to_pandas()["red_far_red"].tolist() == [ratio[n] for n in r.leaves["name"]]

    # The command, on the same plant as a PLY: the dark leaf's cell is empty.
    ply = tmp_path / "plant.ply"
    header = ["ply", "format ascii 1.0", "element vertex 9", "property double x", "property double y",
              "property double z", "element face 3", "property list uchar int vertex_indices", "property int leaf_id",
              "end_header"]
    body = [" ".join(repr(float(c)) for c in v) for v in vertices] + [f"3 {a} {b} {c} {i}" for i, (a, b, c) in
                                                                      enumerate(triangles)]
    ply.write_text("\n".join(header + body) + "\n")
    ply_optics = write(tmp_path, "ply_optics.csv", DARK_OPTICS.replace(",cover,", ",leaf_1,")
                       .replace(",lit,", ",leaf_2,").replace(",dark,", ",leaf_0,"))
    out = tmp_path / "out"
    subprocess.run([str(cli), "score", str(ply), "--sun-zenith", "0", "--dni", "800", "--dhi", "0", "--ground", "none",
                    "-p", "4", "--optics", str(ply_optics), "--receivers", "leaf_0|leaf_2", "-o", str(out), "-q"],
                   check=True)
    lines = [l for l in (out / "plant.leaves.csv").read_text().splitlines() if not l.startswith("#")]
    cells = {row["leaf_id"]: row["red_far_red"] for row in csv.DictReader(lines)}
    assert cells["0"] == "" and float(cells["2"]) == pytest.approx(ratio["lit"], rel=1e-8)
