"""Shared fixtures of the pytest suite of the Python module magfx (run by ctest, label python).

ctest sets PYTHONPATH to the build tree's python/ folder and names the golden vector root and
the magfx command in MAGFX_GOLDEN_DIR and MAGFX_CLI; run by hand, the defaults below apply."""
import os
import pathlib

import pytest

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]


def golden_root() -> pathlib.Path:
    return pathlib.Path(os.environ.get("MAGFX_GOLDEN_DIR", SOURCE_DIR / "vectors" / "golden"))


def golden_sets():
    """(spec, scenario) of every line of vectors/golden/sets.txt."""
    sets = []
    for line in (golden_root() / "sets.txt").read_text().splitlines():
        if line.strip() and not line.startswith("#"):
            spec, scenario = line.split()[:2]
            sets.append((spec, scenario))
    return sets


@pytest.fixture
def golden():
    return golden_root()


@pytest.fixture
def magfx_cli():
    cli = os.environ.get("MAGFX_CLI", str(SOURCE_DIR / "build" / "release" / "apps" / "magfx"))
    if not os.access(cli, os.X_OK):
        pytest.fail(f"the magfx command {cli} is not built (set MAGFX_CLI)")
    return cli
