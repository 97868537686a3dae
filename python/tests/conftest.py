# SPDX-License-Identifier: MIT
"""Shared helpers of the sweepcircle Python tests (run by ctest: PYTHONPATH is the build tree's
python/ folder and SWEEPCIRCLE_FIXTURES the shared fixtures folder)."""
import os
import pathlib

import numpy as np
import pytest



def fixtures_dir():
    """The shared fixtures: $SWEEPCIRCLE_FIXTURES, else ../shared/fixtures beside the checkout."""
    if "SWEEPCIRCLE_FIXTURES" in os.environ:
        return pathlib.Path(os.environ["SWEEPCIRCLE_FIXTURES"])
    return pathlib.Path(__file__).resolve().parents[2].parent / "shared" / "fixtures"


def read_node(path):
    """Points of a Triangle .node file (0- or 1-based, attributes and markers ignored)."""
    rows = []
    for line in pathlib.Path(path).read_text().splitlines():
        line = line.split("#", 1)[0].split()
        if line:
            rows.append(line)
    n = int(rows[0][0])
    assert int(rows[0][1]) == 2, path
    return np.array([[float(r[1]), float(r[2])] for r in rows[1:1 + n]])


def fixture_nodes():
    files = sorted(fixtures_dir().glob("*/*.node"))
    assert files, f"no .node fixtures under {fixtures_dir()}"
    return files


def triangle_set(triangles):
    """Triangles as a set of sorted index triples (orientation-free)."""
    return set(map(tuple, np.sort(np.asarray(triangles), axis=1).tolist()))


def coordinate_triangle_set(points, triangles):
    """Triangles as a set of sorted coordinate triples: comparable across input orders."""
    p = np.asarray(points)
    return {tuple(sorted(map(tuple, p[t].tolist()))) for t in np.asarray(triangles)}


# Every test asserts something: a skipped test is a failure here, never a silent pass.
@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    if report.skipped:
        report.outcome = "failed"
        report.longrepr = f"{item.nodeid}: skipped tests are not allowed in this suite: {report.longrepr}"


# Hypothesis: reproducible in CI (derandomised, no example database), no deadline (a shared,
# loaded machine must not turn slowness into failures).
from hypothesis import settings  # noqa: E402

settings.register_profile("sweepcircle", deadline=None, derandomize=True, database=None,
                          max_examples=400)
settings.load_profile("sweepcircle")
