"""The Python example of README.md runs as written: it asserts its own bit-identity and writes
its plot (matplotlib, Agg backend) in a scratch folder where `vectors/` is the source's."""
import os
import pathlib
import re
import subprocess
import sys

import magfx
from conftest import SOURCE_DIR


def readme_example():
    text = (SOURCE_DIR / "README.md").read_text()
    section = text[text.index("\n## Python\n"):]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_readme_example_runs(tmp_path):
    code = readme_example()
    assert len(code.strip().splitlines()) <= 10  # the README promises a short example
    (tmp_path / "vectors").symlink_to(SOURCE_DIR / "vectors")
    package_root = str(pathlib.Path(magfx.__file__).resolve().parents[1])  # a relative PYTHONPATH
    env = {**os.environ, "MPLBACKEND": "Agg", "PYTHONPATH": package_root}   # would not survive cwd
    subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, check=True)
    assert (tmp_path / "heading-error.png").stat().st_size > 1000
