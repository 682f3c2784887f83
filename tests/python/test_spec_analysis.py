"""Specs, constants and quantisation round trips, and the budget and cross-check entry points:
the measured datapath error stays inside the analytic bound."""
import json

import pytest

import magfx


def test_shipped_specs_load_and_round_trip():
    names = magfx.shipped_spec_names()
    assert names == sorted(names)
    assert {"default-16", "low-power-12", "precise-24", "dual-16", "accel-16", "rounded-16"} <= set(names)
    for name in names:
        spec = magfx.load_spec(name)
        assert spec.name == name
        assert magfx.parse_spec(spec.to_json()) == spec
    with pytest.raises(ValueError, match="no-such-spec"):
        magfx.load_spec("no-such-spec")


@pytest.mark.parametrize("name", ["default-16", "low-power-12", "precise-24"])
def test_quantise_of_dequantised_constants_is_exact(name):
    spec = magfx.load_spec(name)
    k = magfx.default_constants(spec)
    exact = magfx.dequantise(spec, k)
    back, errors = magfx.quantise(spec, exact["calibration"], exact["deviation"],
                                  exact["declination_deg"])
    for field in ("offset", "matrix", "deviation"):  # sensor 1: these specs have one sensor
        assert list(getattr(back, field)) == list(getattr(k, field)), field
    assert back.declination == k.declination
    assert errors["offset_counts"] == 0 and errors["matrix_abs"] == 0


def test_quantise_rounds_to_the_formats():
    spec = magfx.load_spec("default-16")
    cal = {"offset": [100.3, -20.7, 5.0], "matrix": [[1.01, 0.002, 0], [0.002, 0.99, 0], [0, 0, 1]]}
    k, errors = magfx.quantise(spec, cal, (0.8, -1.3, 0.6, 0.25, -0.35), 3.5)
    assert list(k.offset) == [round(100.3 * 256), round(-20.7 * 256), 5 * 256]  # offset.frac = 8
    assert 0 < errors["offset_counts"] <= 0.5 / 256
    assert errors["matrix_abs"] <= 0.5 / (1 << 20)
    with pytest.raises(ValueError, match="matrix"):
        magfx.quantise(spec, {**cal, "matrix": [[5, 0, 0], [0, 1, 0], [0, 0, 1]]})


def test_cross_check_stays_inside_the_budget():
    spec = magfx.load_spec("default-16")
    bound = magfx.budget(spec)["datapath"]["heading_lsb"]
    r = magfx.cross_check(spec, samples=20000, seed=3)
    assert r["evaluated"] > 19000
    measured = float.fromhex(r["datapath"]["heading_lsb"]["max"])
    assert 0 < measured <= bound
    assert r["bound_violations"] == 0
    narrower = magfx.budget(spec, envelope={"max_inclination_deg": 60})["datapath"]["heading_lsb"]
    assert narrower < bound  # a stronger weakest field gives a tighter bound
    with pytest.raises(KeyError, match="bogus"):
        magfx.budget(spec, envelope={"bogus": 1})
    json.dumps(r)  # plain JSON types throughout


def test_calibration_file_constants_equal_quantise_of_the_file(tmp_path):
    calib = tmp_path / "calib.json"
    calib.write_text(json.dumps({"method": "ellipsoid-lm", "offset": [120.5, -340.25, 77.0],
                                 "matrix": [[1.02, 0.01, 0], [0.01, 0.98, -0.005], [0, -0.005, 1]],
                                 "field_radius": 1200.0}))
    spec = magfx.load_spec("default-16")
    from_files = magfx.constants_from_files(spec, str(calib), "", 2.5)
    cal = magfx.read_calibration(str(calib))
    assert cal["matrix"][1][2] == -0.005 and cal["field_radius"] == 1200.0
    k, _ = magfx.quantise(spec, cal, declination_deg=2.5)
    assert list(k.offset) == list(from_files.offset) and list(k.matrix) == list(from_files.matrix)
    assert k.declination == from_files.declination
    with pytest.raises(RuntimeError, match="nonexistent"):
        magfx.read_calibration(str(tmp_path / "nonexistent.json"))
