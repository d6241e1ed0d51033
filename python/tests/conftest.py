"""Shared fixtures: the `tents` program, the source tree and Gmsh, as CTest passes them
(python/CMakeLists.txt sets TENTS_EXE, TENTS_SOURCE_DIR and TENTS_GMSH)."""

import json
import os
import pathlib
import shutil
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("TENTS_SOURCE_DIR",
                                     pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE


@pytest.fixture(scope="session")
def tents_exe():
    exe = os.environ.get("TENTS_EXE") or shutil.which("tents")
    if not exe:
        pytest.fail("TENTS_EXE is not set and no `tents` on PATH (run the tests through ctest)")
    return exe


@pytest.fixture(scope="session")
def gmsh():
    exe = os.environ.get("TENTS_GMSH")
    if not exe or not os.path.exists(exe):  # CMake passes GMSH-NOTFOUND when it has none
        exe = shutil.which("gmsh")
    if not exe:
        pytest.skip("gmsh not installed (scripts/setup.sh installs it)")
    return exe


def run_cli(exe, *args, expect=0):
    done = subprocess.run([exe, *map(str, args)], capture_output=True, text=True)
    if expect is not None:
        assert done.returncode == expect, done.stderr
    return done


def read_json(path):
    with open(path) as f:
        return json.load(f)


def mesh_with_gmsh(gmsh_exe, geo, out, dimension=2):
    """Meshes a .geo with Gmsh, its option files kept out of the user's home."""
    env = dict(os.environ, HOME=str(pathlib.Path(out).parent))
    subprocess.run([gmsh_exe, f"-{dimension}", str(geo), "-o", str(out), "-v", "0"], check=True,
                   env=env, capture_output=True)
    return out
