"""Pipeline and Block on numpy arrays: the batch path equals sample-by-sample runs, and bad
input is refused with the column, index and value named."""
import numpy as np
import pytest

import magfx


def random_inputs(pipe, n, rng):
    arrays = {}
    for col in pipe.inputs:
        w = col["width"]
        lo, hi = (-(1 << (w - 1)), 1 << (w - 1)) if col["signed"] else (0, 1 << w)
        arrays[col["name"]] = rng.integers(lo, hi, size=n, dtype=np.int64)
    return arrays


@pytest.mark.parametrize("spec", ["default-16", "low-power-12", "precise-24"])
def test_batch_run_equals_single_sample_runs(spec):
    rng = np.random.default_rng(5)
    pipe = magfx.Pipeline(spec)
    inputs = random_inputs(pipe, 300, rng)  # several run_batch blocks and a short tail
    batch = pipe.run(inputs)
    assert set(batch) == {c["name"] for c in pipe.outputs}
    for k in range(0, 300, 7):
        one = pipe.run({name: values[k:k + 1] for name, values in inputs.items()})
        for name, values in one.items():
            assert values[0] == batch[name][k], (name, k)


def test_constants_change_the_result():
    spec = magfx.load_spec("default-16")
    k = magfx.default_constants(spec)
    inputs = random_inputs(magfx.Pipeline(spec), 64, np.random.default_rng(6))
    base = magfx.Pipeline(spec, k).run(inputs)["heading"]
    k.declination = k.declination + 16  # one heading LSB is 16 deviation-coefficient LSBs
    shifted = magfx.Pipeline(spec, k).run(inputs)["heading"]
    assert np.array_equal((base + 1) % (1 << 16), shifted)


def test_bad_inputs_are_named():
    pipe = magfx.Pipeline("default-16")
    ok = {"mag_x": [1, 2], "mag_y": [3, 4], "mag_z": [5, 6], "pitch": [0, 0], "roll": [0, 0]}
    with pytest.raises(KeyError, match="roll"):
        pipe.run({k: v for k, v in ok.items() if k != "roll"})
    with pytest.raises(ValueError, match=r"mag_y\[1\] = 40000"):
        pipe.run({**ok, "mag_y": [3, 40000]})
    with pytest.raises(ValueError, match="pitch"):
        pipe.run({**ok, "pitch": [0, -1]})
    with pytest.raises(TypeError, match="mag_x"):
        pipe.run({**ok, "mag_x": [1.5, 2.0]})
    with pytest.raises(ValueError, match="mag_z"):
        pipe.run({**ok, "mag_z": [5]})


def test_status_word_is_an_output_column():
    # docs/status.md: bit 2 level_clipped (MR = 1.5 I saturates level_x at 2^15 counts, issue 15),
    # bit 4 weak horizontal field, bit 6 an input at its rail; a clean sample gives 0.
    spec = magfx.load_spec("default-16")
    k = magfx.default_constants(spec)
    pipe = magfx.Pipeline(spec)
    col = {c["name"]: c for c in pipe.outputs}["status"]
    assert (col["width"], col["signed"]) == (8, False)
    k.matrix = [round(1.5 * (1 << spec.matrix.frac)) if i % 4 == 0 else 0 for i in range(9)]
    k.offset = [0, 0, 0]
    out = magfx.Pipeline(spec, k).run({"mag_x": [30000, 3000, 5, 32767],
                                       "mag_y": [-20000, -2000, 0, 0],
                                       "mag_z": [0, 0, 300, 0],
                                       "pitch": [0, 0, 0, 0], "roll": [0, 0, 0, 0]})
    assert list(out["status"]) == [4, 0, 16, 64 | 4]
