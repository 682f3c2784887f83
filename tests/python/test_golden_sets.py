"""The module recomputes every committed golden set (written by the C++ `magfx vectors`) bit for
bit, and a freshly generated set of the command, through read_vectors and Block/Pipeline.run."""
import subprocess

import numpy as np
import pytest

import magfx
from conftest import golden_root, golden_sets


def assert_outputs_equal(vectors, computed, manifest):
    outputs = [c["name"] for c in manifest.columns if c["direction"] == "output"]
    timing = [n for n in outputs if n.startswith("cycle_")]  # rtl-model timing, not the block's
    assert sorted(set(outputs) - set(timing)) == sorted(computed)
    for name, values in computed.items():
        assert values.dtype == vectors[name].dtype, name
        mismatch = np.flatnonzero(values != vectors[name])
        assert mismatch.size == 0, f"{name}: first mismatch at record {mismatch[:1]}"


@pytest.mark.parametrize("spec,scenario", golden_sets())
def test_golden_set_recomputed_bit_for_bit(spec, scenario):
    folder = golden_root() / spec / scenario
    vectors, computed = magfx.recompute(str(folder))
    assert_outputs_equal(vectors, computed, magfx.read_manifest(str(folder)))


def test_pipeline_equals_a_fresh_cli_set(magfx_cli, tmp_path):
    out = tmp_path / "set"
    subprocess.run([magfx_cli, "vectors", "--spec", "low-power-12", "--scenario", "random",
                    "--count", "3000", "--seed", "11", "--no-rtl", "--out", str(out)],
                   check=True, capture_output=True)
    vectors = magfx.read_vectors(str(out))
    computed = magfx.Pipeline("low-power-12").run(vectors)
    assert_outputs_equal(vectors, computed, magfx.read_manifest(str(out)))
