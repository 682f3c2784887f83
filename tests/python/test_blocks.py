"""The CORDIC units and matvec by their own config, configured as the vector sets configure
them from the spec, equal the committed block sets of default-16 bit for bit."""
import json

import numpy as np

import magfx


def spec_fields(folder):
    return json.loads(magfx.read_manifest(str(folder)).spec.to_json())


def test_cordic_atan2_equals_its_golden_set(golden):
    folder = golden / "default-16" / "cordic-atan2"
    s, v = spec_fields(folder), magfx.read_vectors(str(folder))
    c = s["heading"]["cordic"]
    unit = magfx.CordicAtan2(s["level"]["width"], s["heading"]["bits"], c["iterations"],
                             c["guard_bits"], c["angle_guard_bits"], s["heading"]["rounding"],
                             compensate_gain=False)
    angle, magnitude = unit(v["y"], v["x"])
    assert np.array_equal(angle, v["angle"]) and np.array_equal(magnitude, v["magnitude"])


def test_cordic_sincos_equals_its_golden_set(golden):
    folder = golden / "default-16" / "cordic-sincos"
    s, v = spec_fields(folder), magfx.read_vectors(str(folder))
    c = s["tilt"]["cordic"]
    unit = magfx.CordicRotate(s["tilt"]["trig"]["width"], s["attitude"]["bits"], c["iterations"],
                              c["guard_bits"], c["angle_guard_bits"], s["tilt"]["trig"]["rounding"])
    cos, sin = unit.sincos(v["angle"])
    assert np.array_equal(cos, v["cos"]) and np.array_equal(sin, v["sin"])
    # (2^17, 0) rotated is (cos, sin) at half the Q2.18 scale: the same rotation, within an LSB
    x, y = unit.rotate(np.full(len(cos), 1 << 17), np.zeros(len(cos), dtype=np.int64), v["angle"])
    assert np.abs(2 * x - cos).max() <= 2 and np.abs(2 * y - sin).max() <= 2


def test_matvec_equals_its_golden_set(golden):
    folder = golden / "default-16" / "matvec"
    manifest, v = magfx.read_manifest(str(folder)), magfx.read_vectors(str(folder))
    cols = {c["name"]: c for c in manifest.columns}
    spec = manifest.spec
    m = np.stack([v[f"m{r}{c}"] for r in range(3) for c in range(3)], axis=1)
    x = np.stack([v["v_x"], v["v_y"], v["v_z"]], axis=1)
    out = magfx.matvec(m, x, magfx.QFormat(spec.matrix.width, spec.matrix.frac),
                       magfx.QFormat(cols["v_x"]["width"], cols["v_x"]["frac"]),
                       magfx.QFormat(spec.calibrated.width, spec.calibrated.frac, True,
                                     spec.calibrated.rounding, spec.calibrated.overflow))
    assert np.array_equal(out, np.stack([v["out_x"], v["out_y"], v["out_z"]], axis=1))


def test_unit_configs_and_inputs_are_checked():
    import pytest
    with pytest.raises(ValueError, match="iterations = 99"):
        magfx.CordicAtan2(16, 16, 99, 4, 4)
    with pytest.raises(ValueError, match="'nearest'"):
        magfx.CordicRotate(16, 16, 18, 4, 4, "nearest")
    with pytest.raises(ValueError, match="32768"):
        magfx.CordicAtan2.sized(16, 16)([32768], [0])
    with pytest.raises(ValueError, match=r"angle\[0\] = 65536"):
        magfx.CordicRotate(16, 16, 18, 4, 4).sincos([65536])
