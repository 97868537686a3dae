# SPDX-License-Identifier: MIT
"""Packaging check: `cmake --install BUILD --prefix TMP --component sweepcircle_python`, then
import the package from TMP/SITEDIR in an isolated interpreter (no PYTHONPATH, no build tree),
triangulate and verify with it, and run the example script (examples/python) with it.
Usage: check_install.py CMAKE BUILD_DIR SITEDIR EXAMPLE"""
import pathlib
import subprocess
import sys
import tempfile

cmake, build, sitedir, example = sys.argv[1:5]
with tempfile.TemporaryDirectory() as prefix:
    subprocess.run([cmake, "--install", build, "--prefix", prefix, "--component", "sweepcircle_python"],
                   check=True, stdout=subprocess.DEVNULL)
    site = pathlib.Path(sitedir) if pathlib.Path(sitedir).is_absolute() else pathlib.Path(prefix) / sitedir
    installed = sorted(str(p.relative_to(prefix)) for p in pathlib.Path(prefix).rglob("*") if p.is_file())
    print("installed:", *installed, sep="\n  ")
    assert (site / "sweepcircle" / "__init__.py").is_file(), "no __init__.py in the site directory"
    assert list((site / "sweepcircle").glob("_sweepcircle*.so")), "no extension in the site directory"
    for f in installed:  # nothing may point back to the build tree
        assert build.encode() not in (pathlib.Path(prefix) / f).read_bytes(), f"{f} names {build}"
    script = f"""
import sys
sys.path.insert(0, {str(site)!r})
import sweepcircle
assert sweepcircle.__file__.startswith({str(site)!r}), sweepcircle.__file__
t = sweepcircle.triangulate([[0, 0], [1, 0], [0, 1], [1, 1], [0.5, 0.5]])
assert len(t.triangles) == 4 and t.verify().ok
assert sweepcircle.orient2d([0, 0], [1, 0], [0, 1]) == 1
print("imported", sweepcircle.__version__, "from", sweepcircle.__file__)
import runpy
sys.argv = [{example!r}, "--output", {str(pathlib.Path(prefix) / "example.png")!r}]
runpy.run_path({example!r}, run_name="__main__")
"""
    # -I: isolated mode (ignores PYTHONPATH and the user site; the current directory is not searched)
    subprocess.run([sys.executable, "-I", "-c", script], check=True, cwd=prefix)
    assert (pathlib.Path(prefix) / "example.png").stat().st_size > 10000, "the example drew nothing"
