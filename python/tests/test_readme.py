"""The README's ten-line example (python/examples/readme_example.py) runs as written."""

import os
import pathlib
import re
import shutil
import subprocess
import sys

import tents


def test_readme_example(source_dir, gmsh, tmp_path):
    example = source_dir / "python/examples/readme_example.py"
    lines = [l for l in example.read_text().splitlines() if l.strip()]
    assert len(lines) <= 10, "the README promises ten lines"
    # gmsh on PATH as the README assumes; the example's outputs in a scratch folder.
    env = dict(os.environ, HOME=str(tmp_path),
               PATH=os.pathsep.join([str(pathlib.Path(gmsh).parent), os.environ["PATH"]]))
    geo = source_dir / "meshes/geo/square_with_holes.geo"
    done = subprocess.run([sys.executable, str(example), str(geo)], cwd=tmp_path, env=env,
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    out = done.stdout.strip()
    # The square with two holes has measure 7/8: the slab [0, 0.5] has volume 7/16 exactly.
    assert re.fullmatch(r"\d+ tents, k = \d+, \d+ levels, volume 7/16: CERTIFIED", out), out
    vtu = tmp_path / "demo-out/slab.vtu"
    back = tents.read_spacetime_mesh(vtu)
    assert back.dimension == 2 and len(back.simplices) > 0
    # The file alone, as `tents certify slab.vtu --domain-volume 7/8` (the boundary nodes
    # are doubles, so the kernel's domain has exactly that measure).
    again = tents.certify(vtu, domain_volume="7/8", t0=0, t1=0.5)
    assert again["certified"] and again["volume_ok"], again
    assert shutil.which("gmsh", path=env["PATH"])
