"""skyleaf.caribu on CARIBU's own files (../shared/caribu): the readers, the sky written
and read back, run()'s per-label answer against the geometry and against skyleaf.score."""
import pathlib

import numpy as np
import pytest

import skyleaf
from skyleaf import caribu

ROOT = pathlib.Path(__file__).resolve().parents[2]
CARIBU = ROOT.parent / "shared" / "caribu"
FILTER_LABEL = 100000101000  # filterT.can: every square is this one label (species 1, organ 101)


@pytest.fixture(scope="module")
def files() -> pathlib.Path:
    if not (CARIBU / "filterT.can").exists():
        pytest.skip(f"CARIBU's files are not at {CARIBU}")
    return CARIBU


def layer_of(can):
    """Each triangle's layer z (cm) of filterT: 5, 10 or 15."""
    v, t = can.scene.vertices, can.scene.triangles
    return np.round(v[t[:, 0], 2] * 100.0).astype(int)


def test_read_can_gives_a_scene_with_its_labels(files):
    can = caribu.read_can(files / "filterT.can", unit="cm")
    assert len(can.triangle_label) == 192 and can.triangle_label.dtype == np.int64
    assert can.label.dtype == np.uint64 and can.label.tolist() == [FILTER_LABEL]
    assert (can.species.tolist(), can.plant.tolist(), can.organ.tolist(), can.element.tolist()) == ([1], [0], [101], [0])
    assert can.opaque.tolist() == [False]
    assert can.scene.leaf_ids.tolist() == [FILTER_LABEL]
    assert can.scene.vertices[:, 2].max() == pytest.approx(0.15, abs=1e-15)  # 15 cm
    test = caribu.read_can(files / "test.can")
    assert 19 in test.species.tolist()  # test.can's 1900001001001: species 19 (two digits)


def test_filter_under_the_zenith_is_the_geometry_and_skyleaf_score(files):
    """filterT: 3 layers of 32 squares of 2.5 cm, half cover each, placed so that the
    zenith light reaches all of the top layer, half of the middle and a quarter of the
    bottom (docs/caribu.md; tests/caribu/caribu_cli_test.cpp computes each triangle from
    the geometry): 350 of the 600 cm2 lit, so Ei = 350/600 per label."""
    can = caribu.read_can(files / "filterT.can", unit="cm")
    out = caribu.run(can, files / "zenith.light", opt=files / "par.opt", per_triangle=True)
    assert set(out) == {"Eabs", "Ei", "Ei_sup", "Ei_inf", "area", "raw"}
    assert out["area"][FILTER_LABEL] == pytest.approx(600e-4, rel=1e-12)  # m2 (CaribuScene._convert)
    assert out["Ei"][FILTER_LABEL] == pytest.approx(350.0 / 600.0, rel=1e-12)
    assert out["Ei_sup"][FILTER_LABEL] == pytest.approx(350.0 / 600.0, rel=1e-12)
    assert out["Ei_inf"][FILTER_LABEL] == 0.0  # a light from above reaches no lower face
    # Per layer, each triangle fully lit or fully shaded, the layers at 1, 1/2, 1/4.
    ei = np.array(out["raw"]["Ei_sup"][FILTER_LABEL])
    assert np.all((np.abs(ei) < 1e-12) | (np.abs(ei - 1.0) < 1e-12))
    z = layer_of(can)
    for layer, lit in ((15, 1.0), (10, 0.5), (5, 0.25)):
        assert ei[z == layer].mean() == pytest.approx(lit, abs=1e-12)
    # par.opt species 1: rho = 0.1, tau = 0.05 on both faces.
    assert out["Eabs"][FILTER_LABEL] == pytest.approx((1 - 0.1 - 0.05) * 350.0 / 600.0, rel=1e-12)
    # skyleaf.score on the same Scene: the leaf (the label) irradiance is Ei.
    leaves = skyleaf.score(can.scene, caribu.read_lights(files / "zenith.light")).leaves
    assert leaves["leaf_id"].tolist() == [FILTER_LABEL]
    assert out["Ei"][FILTER_LABEL] == pytest.approx(leaves["irradiance_w_m2"][0], rel=1e-12)
    assert out["area"][FILTER_LABEL] == pytest.approx(leaves["area_m2"][0], rel=1e-12)


def test_eabs_is_each_face_times_its_absorptance(files, tmp_path):
    """A light from below (vz > 0) lands on the inf faces: with faces of unequal optics
    Eabs = (1 - rho_sup - tau_sup) Ei_sup + (1 - rho_inf - tau_inf) Ei_inf, and
    Ei = Eabs / (1 - (rho_sup + tau_sup + rho_inf + tau_inf) / 2) (caribu.py get_incident)."""
    opt_path = tmp_path / "uneven.opt"
    opt_path.write_text("n 1\ns d 0.2\ne d 0.1  d 0.1 0.05  d 0.3 0.2\n")
    opt = caribu.read_opt(opt_path)
    assert opt["band"] == "uneven" and opt["soil_reflectance"] == 0.2
    sp = opt["species"][0]
    assert (sp["rho_sup"], sp["tau_sup"], sp["rho_inf"], sp["tau_inf"]) == (0.1, 0.05, 0.3, 0.2)
    out = caribu.run(files / "filterT.can", [(1.0, (0, 0, -1)), (0.5, (0.0, 0.0, 1.0))], opt=opt_path,
                     unit="cm")
    sup, inf = out["Ei_sup"][FILTER_LABEL], out["Ei_inf"][FILTER_LABEL]
    assert sup == pytest.approx(350.0 / 600.0, rel=1e-12)
    assert inf == pytest.approx(0.5 * 350.0 / 600.0, rel=1e-12)  # the filter seen from below: the same fractions
    eabs = (1 - sp["rho_sup"] - sp["tau_sup"]) * sup + (1 - sp["rho_inf"] - sp["tau_inf"]) * inf
    assert out["Eabs"][FILTER_LABEL] == pytest.approx(eabs, rel=1e-12)
    alpha = 1 - (sp["rho_sup"] + sp["tau_sup"] + sp["rho_inf"] + sp["tau_inf"]) / 2
    assert out["Ei"][FILTER_LABEL] == pytest.approx(eabs / alpha, rel=1e-12)
    # Without an .opt, CaribuScene's default material (0.06, 0.07) on both faces.
    plain = caribu.run(files / "filterT.can", files / "zenith.light", unit="cm")
    assert plain["Eabs"][FILTER_LABEL] == pytest.approx((1 - 0.13) * 350.0 / 600.0, rel=1e-12)


def test_the_scene_unit_changes_areas_not_irradiances(files):
    cm = caribu.run(files / "filterT.can", files / "zenith.light", unit="cm")
    m = caribu.run(files / "filterT.can", files / "zenith.light", unit="m")
    assert m["area"][FILTER_LABEL] == pytest.approx(600.0, rel=1e-12)
    assert cm["area"][FILTER_LABEL] == pytest.approx(m["area"][FILTER_LABEL] * 1e-4, rel=1e-12)
    assert cm["Ei"][FILTER_LABEL] == pytest.approx(m["Ei"][FILTER_LABEL], rel=1e-12)


def test_turtle_sky_on_the_periodic_tile_is_bounded_by_the_sky(files):
    sky = caribu.read_lights(files / "Turtle46soc.light")
    assert len(sky) == 46
    rows = np.loadtxt(files / "Turtle46soc.light")
    qi = rows[:, 0].sum()  # CaribuScene.getIncidentEnergy: Qi, the horizontal irradiance
    can = caribu.read_can(files / "filterT.can", unit="cm", pattern=files / "filter.8")
    out = caribu.run(can, sky, per_triangle=True)
    x0, y0, x1, y1 = caribu.read_pattern(files / "filter.8", unit="cm")
    assert (x0, y0, x1, y1) == pytest.approx((0.0, 0.0, 0.2, 0.2), abs=1e-15)
    einc = qi * (x1 - x0) * (y1 - y0)  # getIncidentEnergy's Einc, on the pattern's ground
    intercepted = sum(out["Ei"][k] * out["area"][k] for k in out["area"])
    assert 0.0 < intercepted <= einc * (1 + 1e-12)
    # Nothing is above the top layer of the infinite canopy: its faces up get the whole
    # sky's horizontal irradiance, every lower face less; no light reaches a face down.
    ei = np.array(out["raw"]["Ei_sup"][FILTER_LABEL])
    z = layer_of(can)
    np.testing.assert_allclose(ei[z == 15], qi, rtol=1e-12, atol=0)
    assert np.all(ei <= qi * (1 + 1e-12)) and ei[z < 15].mean() < qi
    assert out["Ei_inf"][FILTER_LABEL] == 0.0
    with pytest.raises(ValueError, match="cannot be moved"):
        can.scene.update_vertices(can.scene.vertices)
    alone = caribu.run(files / "filterT.can", sky, unit="cm")
    assert alone["Ei"][FILTER_LABEL] != pytest.approx(out["Ei"][FILTER_LABEL], rel=1e-6)


def test_scene_dict_and_light_tuples_are_caribus_inputs(files):
    can = caribu.read_can(files / "filterT.can", unit="cm")
    v, t = can.scene.vertices * 100.0, can.scene.triangles  # back to cm
    scene = {FILTER_LABEL: [[tuple(v[i]) for i in tri] for tri in t]}
    out = caribu.run(scene, [(1, (0, 0, -1))], unit="cm")
    assert out["Ei"][FILTER_LABEL] == pytest.approx(350.0 / 600.0, rel=1e-12)
    default = caribu.run(scene, unit="cm")  # CaribuScene.default_light
    assert default["Ei"] == pytest.approx(out["Ei"], rel=1e-15)


def test_a_sky_written_as_light_reads_back_equal(tmp_path):
    sky = skyleaf.sky(lat=51.97, lon=5.67, at="2026-06-21T10:00:00Z", lights=64)
    path = tmp_path / "sky.light"
    caribu.write_lights(sky, path)
    back = caribu.read_lights(path)
    assert len(back) == len(sky)
    np.testing.assert_allclose(back.directions, sky.directions, rtol=0, atol=1e-12)
    np.testing.assert_allclose(back.lights["excitance_w_m2"], sky.lights["excitance_w_m2"], rtol=1e-12, atol=0)
    # The sun and the sky lights come from above, the ground light from below.
    assert list(back.lights["kind"] == "ground") == list(sky.lights["kind"] == "ground")


def test_direct_false_needs_optics_and_infinite_a_pattern(files):
    with pytest.raises(ValueError, match="direct=False needs opt="):
        caribu.run(files / "filterT.can", files / "zenith.light", unit="cm", direct=False)
    with pytest.raises(ValueError, match="pattern"):
        caribu.run(files / "filterT.can", files / "zenith.light", unit="cm", infinite=True)


BLACK_OPT = "n 1\ns d 0\ne d 0   d 0 0  d 0 0\n"


@pytest.mark.parametrize("pattern", [None, "filter.8"])
def test_direct_false_with_black_leaves_and_soil_is_the_direct_answer(files, tmp_path, pattern):
    opt = tmp_path / "black.opt"
    opt.write_text(BLACK_OPT)
    pattern = files / pattern if pattern else None
    can = caribu.read_can(files / "filterT.can", unit="cm", pattern=pattern)
    direct = caribu.run(can, files / "Turtle16uoc.light", opt=opt, pattern=pattern)
    scattered = caribu.run(can, files / "Turtle16uoc.light", opt=opt, pattern=pattern, direct=False)
    for name in ("Eabs", "Ei", "Ei_sup", "Ei_inf", "area"):
        assert scattered[name][FILTER_LABEL] == pytest.approx(direct[name][FILTER_LABEL], rel=1e-12, abs=1e-15), name
    assert scattered["summary"]["bands"]["black"]["bounces"] == [] or all(
        b["shot_w"] == 0.0 for b in scattered["summary"]["bands"]["black"]["bounces"])


@pytest.mark.parametrize("pattern", [None, "filter.8"])
def test_direct_false_adds_the_scattered_light_and_conserves_energy(files, pattern):
    pattern = files / pattern if pattern else None
    can = caribu.read_can(files / "filterT.can", unit="cm", pattern=pattern)
    direct = caribu.run(can, files / "Turtle16uoc.light", opt=files / "par.opt", pattern=pattern)
    out = caribu.run(can, files / "Turtle16uoc.light", opt=files / "par.opt", pattern=pattern, direct=False)
    black_soil = caribu.run(can, files / "Turtle16uoc.light", opt=files / "par.opt", pattern=pattern, direct=False,
                            soil=False)
    for name in ("Eabs", "Ei", "Ei_sup", "Ei_inf"):
        assert out[name][FILTER_LABEL] > direct[name][FILTER_LABEL], name
        assert black_soil[name][FILTER_LABEL] >= direct[name][FILTER_LABEL] - 1e-15, name
    # The soil (s = 0.15) lights the lower faces: more there than with a black soil.
    assert out["Ei_inf"][FILTER_LABEL] > black_soil["Ei_inf"][FILTER_LABEL]
    # Energy: what the lights brought is absorbed by the label and the soil, escapes or
    # is still in flight, to rounding; the label's Eabs x area is the leaves' absorbed.
    energy = out["summary"]["bands"]["par"]["energy"]
    assert energy["balance_error"] < 1e-9
    assert out["summary"]["bands"]["par"]["converged"]
    total = energy["absorbed_leaves_w"] + energy["absorbed_other_w"] + energy["absorbed_ground_w"] + \
        energy["escaped_sky_w"] + energy["in_flight_w"]
    assert total == pytest.approx(energy["incident_w"], rel=1e-9)
    absorbed = out["Eabs"][FILTER_LABEL] * out["area"][FILTER_LABEL]
    assert absorbed == pytest.approx(energy["absorbed_leaves_w"], rel=1e-9)
    # Eabs is at most (1 - rho - tau) of all that arrives on both faces (par.opt species 1).
    assert out["Eabs"][FILTER_LABEL] == pytest.approx(
        0.85 * (out["Ei_sup"][FILTER_LABEL] + out["Ei_inf"][FILTER_LABEL]), rel=1e-9)


def test_several_opt_files_give_one_answer_per_band(files):
    out = caribu.run(files / "filterT.can", files / "zenith.light", unit="cm", pattern=files / "filter.8",
                     opt=[files / "par.opt", files / "nir.opt"], direct=False)
    assert set(out) == {"par", "nir"}
    # NIR leaves scatter far more than PAR ones: more light reaches the lower faces.
    assert out["nir"]["Ei_inf"][FILTER_LABEL] > out["par"]["Ei_inf"][FILTER_LABEL]
    alone = caribu.run(files / "filterT.can", files / "zenith.light", unit="cm", pattern=files / "filter.8",
                       opt=files / "par.opt", direct=False)
    assert alone["Ei"] == out["par"]["Ei"]
    direct = caribu.run(files / "filterT.can", files / "zenith.light", unit="cm", opt=[files / "par.opt",
                                                                                        files / "nir.opt"])
    assert set(direct) == {"par", "nir"} and direct["par"]["Ei"] == direct["nir"]["Ei"]


@pytest.mark.parametrize("name, good, bad, line", [
    ("filterT.can", "p 1 100000101000 3", "p 1 100000101000 x", 2),
    ("zenith.light", "1 0 0 -1", "1 0 0 0", 1),
    ("par.opt", "s d 0.15", "s d 1.5", None),
    ("filter.8", "20 20", "20 x", 2),
])
def test_bad_files_name_the_file_and_the_line(files, tmp_path, name, good, bad, line):
    text = (files / name).read_text()
    assert good in text
    lines = text.splitlines()
    number = next(i for i, l in enumerate(lines, 1) if good in l) if line is None else line
    if line is not None:
        assert good in lines[line - 1]
    lines[number - 1] = lines[number - 1].replace(good, bad, 1)
    path = tmp_path / name
    path.write_text("\n".join(lines) + "\n")
    read = {".can": lambda p: caribu.read_can(p), ".light": caribu.read_lights, ".opt": caribu.read_opt,
            ".8": caribu.read_pattern}[path.suffix]
    with pytest.raises(ValueError, match=f"{path.name}:{number}:"):
        read(path)


def test_a_missing_file_is_a_value_error(tmp_path):
    with pytest.raises(ValueError, match="nothing.can"):
        caribu.read_can(tmp_path / "nothing.can")


def test_caribus_own_single_triangle_figures(tmp_path):
    """The figures of CARIBU's own tests under a light of 100 from the zenith: a
    translucent (0.06, 0.04) triangle gets Ei_sup 100, Ei_inf 0, Eabs 90; flipped, the
    light lands on its inf face; an opaque stem of reflectance 0.1 gets Ei 100, Eabs 90
    (openalea libcaribu tests: test_raycasting_translucent_triangle,
    test_raycasting_two_triangles_no_occlusion)."""
    opt = tmp_path / "band1.opt"
    opt.write_text("n 1\ns d 0.2\ne d 0.1  d 0.06 0.04  d 0.06 0.04\n")
    up = [(0, 0, 0), (2 ** 0.5, 0, 0), (0, 2 ** 0.5, 0)]
    leaf, flipped, stem = 100000001000, 100000002000, 100000000000  # species 1; organs 1, 2, 0 (opaque)
    scene = {leaf: [up], flipped: [[(x + 5, y, z) for x, y, z in reversed(up)]],
             stem: [[(x + 10, y, z) for x, y, z in up]]}
    out = caribu.run(scene, [(100, (0, 0, -1))], opt=opt, per_triangle=True)
    assert out["raw"]["Ei_inf"] == pytest.approx({leaf: [0.0], flipped: [100.0], stem: [0.0]}, abs=1e-12)
    assert out["area"] == pytest.approx({leaf: 1.0, flipped: 1.0, stem: 1.0}, rel=1e-12)
    assert (out["Ei_sup"][leaf], out["Ei_inf"][leaf]) == pytest.approx((100, 0), abs=1e-12)
    assert (out["Ei_sup"][flipped], out["Ei_inf"][flipped]) == pytest.approx((0, 100), abs=1e-12)
    assert out["Eabs"] == pytest.approx({leaf: 90, flipped: 90, stem: 90}, rel=1e-12)
    assert out["Ei"] == pytest.approx({leaf: 100, flipped: 100, stem: 100}, rel=1e-12)


def test_run_equals_skyleaf_score_on_the_command_line(cli, files, tmp_path):
    """`skyleaf score filterT.can --light Turtle46soc.light --pattern filter.8 --unit cm`:
    its PLY's per-triangle front and back fluxes are run()'s Ei_sup and Ei_inf times the
    triangle areas, to 1e-12."""
    import subprocess

    from test_score import read_binary_ply

    out = tmp_path / "out"
    subprocess.run([str(cli), "score", str(files / "filterT.can"), "--light", str(files / "Turtle46soc.light"),
                    "--pattern", str(files / "filter.8"), "--unit", "cm", "-o", str(out), "-q"], check=True)
    faces = read_binary_ply(out / "filterT.ply")["face"]
    res = caribu.run(files / "filterT.can", files / "Turtle46soc.light", pattern=files / "filter.8", unit="cm",
                     per_triangle=True)
    area = np.array(res["raw"]["area"][FILTER_LABEL])
    np.testing.assert_allclose(np.array(res["raw"]["Ei_sup"][FILTER_LABEL]) * area, faces["flux_front_w"],
                               rtol=1e-12, atol=1e-18)
    np.testing.assert_allclose(np.array(res["raw"]["Ei_inf"][FILTER_LABEL]) * area, faces["flux_back_w"],
                               rtol=1e-12, atol=1e-18)


def caribu_almost_equal(value, want, places):
    """nose's assert_almost_equal(value, want, places), as CARIBU's tests use it."""
    assert round(abs(value - want), places) == 0, (value, want, places)


TRIANGLE_MATERIAL_OPT = "n 1\ns d 0.2\ne d 0.06   d 0.06 0.04  d 0.06 0.04\n"  # (0.06, 0.04) on both faces


def flat_triangle(z):
    r2 = 2.0 ** 0.5
    return [(0.0, 0.0, z), (r2, 0.0, z), (0.0, r2, z)]


def test_radiosity_figures_of_caribus_own_tests(tmp_path):
    """openalea/caribu test/test_simple_triangle.py, radiosity without a soil (caribu.py
    ``radiosity``): two unit triangles 1e-5 apart under 100 from the zenith, material
    (0.06, 0.04): lower Ei 4, Eabs 3.6 (1 decimal), upper Ei 100, Eabs 90; and the stack of
    two such pairs at z = 0.25 and 0.75: Ei 100, 4, 0.1 (1 decimal), 0 from the top. Here
    by skyleaf's transport with a black soil (soil=False), to CARIBU's own tolerances."""
    opt = tmp_path / "leaf.opt"
    opt.write_text(TRIANGLE_MATERIAL_OPT)
    lower, upper = 100001001000, 100001001001
    scene = {lower: [flat_triangle(0.0)], upper: [flat_triangle(1e-5)]}
    r = caribu.run(scene, [(100, (0, 0, -1))], opt=opt, direct=False, soil=False)
    caribu_almost_equal(r["area"][lower], 1, 3)
    caribu_almost_equal(r["Eabs"][lower], 3.6, 1)
    caribu_almost_equal(r["Ei"][lower], 4, 0)
    caribu_almost_equal(r["Eabs"][upper], 90, 0)
    caribu_almost_equal(r["Ei"][upper], 100, 0)
    # What reaches the lower one is what the upper transmits (tau = 0.04), times the
    # series of reflections between the two: 4 (1 + 0.06^2 + ...) to the transport's rays.
    assert r["Ei"][lower] == pytest.approx(4.0 / (1 - 0.06 ** 2), rel=2e-3)

    labels = [100001001000 + i for i in range(4)]
    stack = {labels[0]: [flat_triangle(0.25)], labels[1]: [flat_triangle(0.25 + 1e-5)],
             labels[2]: [flat_triangle(0.75)], labels[3]: [flat_triangle(0.75 + 1e-5)]}
    r = caribu.run(stack, [(100, (0, 0, -1))], opt=opt, direct=False, soil=False)
    lower1, upper1, lower2, upper2 = labels
    caribu_almost_equal(r["Ei"][upper2], 100, 0)
    caribu_almost_equal(r["Ei"][lower2], 4, 0)
    caribu_almost_equal(r["Ei"][upper1], 0.1, 1)
    caribu_almost_equal(r["Ei"][lower1], 0, 0)
