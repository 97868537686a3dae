# SPDX-License-Identifier: MIT
"""ctest's view of pytest is its exit status: check that a failing test and an empty
collection both give a non-zero one, and a skipped test (see conftest.py) too."""
import pathlib
import shutil
import subprocess
import sys
import tempfile

here = pathlib.Path(__file__).resolve().parent


def run(body):
    with tempfile.TemporaryDirectory() as d:
        d = pathlib.Path(d)
        shutil.copy(here / "conftest.py", d / "conftest.py")
        if body is not None:
            (d / "test_case.py").write_text(body)
        return subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", str(d)],
                              capture_output=True, text=True).returncode


checks = {
    "a passing test": ("def test_ok():\n    assert 1 + 1 == 2\n", 0),
    "a failing test": ("def test_fails():\n    assert 1 + 1 == 3\n", 1),
    "a skipped test": ("import pytest\n\ndef test_skipped():\n    pytest.skip('no')\n", 1),
    "no test collected": (None, 5),
}
failed = False
for what, (body, expected) in checks.items():
    rc = run(body)
    print(f"{what}: exit status {rc} (expected {expected})")
    failed |= rc != expected
sys.exit(1 if failed else 0)
