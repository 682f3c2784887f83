"""read_vectors: columns in their declared signedness, and a folder whose files differ from the
manifest (one flipped hex digit, a missing file) refused naming the file."""
import shutil

import numpy as np
import pytest

import magfx


def test_columns_have_the_declared_signedness(golden):
    folder = str(golden / "default-16" / "random")
    vectors = magfx.read_vectors(folder)
    manifest = magfx.read_manifest(folder)
    assert manifest.count == 256 and manifest.block == "pipeline"
    for col in manifest.columns:
        values = vectors[col["name"]]
        assert len(values) == manifest.count
        assert values.dtype == (np.int64 if col["signed"] else np.uint64), col["name"]
        if col["signed"]:
            assert values.min() >= -(1 << (col["width"] - 1)) and values.max() < 1 << (col["width"] - 1)
        else:
            assert values.max() < 1 << col["width"]
    assert vectors["level_x"].min() < 0  # negative values come back negative


def flip_last_digit(path, record):
    lines = path.read_text().splitlines(keepends=True)
    data = [i for i, line in enumerate(lines) if not line.startswith("//")]
    line = lines[data[record]].rstrip("\n")
    lines[data[record]] = line[:-1] + ("1" if line[-1] != "1" else "0") + "\n"
    path.write_text("".join(lines))


def test_a_flipped_digit_is_refused_by_sha256(golden, tmp_path):
    copy = tmp_path / "random"
    shutil.copytree(golden / "default-16" / "random", copy)
    flip_last_digit(copy / "heading.hex", 3)
    with pytest.raises(ValueError, match=r"heading\.hex: SHA-256"):
        magfx.read_vectors(str(copy))


def test_a_missing_file_is_refused_by_name(golden, tmp_path):
    copy = tmp_path / "random"
    shutil.copytree(golden / "default-16" / "random", copy)
    (copy / "level_y.hex").unlink()
    with pytest.raises(RuntimeError, match=r"level_y\.hex"):
        magfx.read_vectors(str(copy))
