"""The module and the command line give the same tents, k, levels and exact volume."""

import numpy as np
import pytest

import tents
from conftest import mesh_with_gmsh, read_json, run_cli


def cli_pitch_and_certify(exe, mesh, until, field_args, tmp_path, extra=()):
    out = tmp_path / "cli.stm"
    pitch_report = tmp_path / "pitch.json"
    run_cli(exe, "pitch", mesh, "--until", until, *field_args, "-o", out, "--report",
            pitch_report, "--certify", "-q", *extra)
    # certify the file alone (a --domain read from a file with decimals that are not doubles
    # is not the domain the kernel pitched: pitch --certify proves coverage of that one).
    certify_report = tmp_path / "certify.json"
    run_cli(exe, "certify", out, "--report", certify_report, "-q")
    return read_json(pitch_report), read_json(certify_report), out


def assert_same(pitch_report, certify_report, slab, report):
    assert slab.GetNTents() == pitch_report["tents"]
    assert slab.stats["simplices"] == pitch_report["simplices"]
    assert slab.k == pitch_report["k"]
    assert slab.GetNLayers() == pitch_report["levels"]
    assert slab.mode == pitch_report["mode"]
    assert report["certified"] and certify_report["certified"] and pitch_report["certified"]
    assert report["coverage_ok"]  # the module proves coverage, as pitch --certify does
    for key in ("k", "levels", "groups", "simplices", "vertices", "causal_faces",
                "interior_faces"):
        assert report[key] == certify_report[key], key
    assert report["total_volume"] == certify_report["total_volume"]
    assert pitch_report["certificate"]["total_volume"] == report["total_volume"]["exact"]


CASES = [
    # mesh (relative to the source tree), T, field: (cli args, python keywords)
    ("meshes/data/strip-equilateral.msh", "1", (["--slope", "0.5"], {"slope": 0.5})),
    ("meshes/data/interval-10.sm", "2", (["--wave-speed", "3"], {"wave_speed": 3})),
    ("meshes/data/hexagon.off", "0.5", (["--field", "sine:0.8,0.3,1"],
                                         {"field": "sine:0.8,0.3,1"})),
]


@pytest.mark.parametrize("mesh,until,field", CASES, ids=[c[0].split("/")[-1] for c in CASES])
def test_same_as_cli(tents_exe, source_dir, tmp_path, mesh, until, field):
    path = source_dir / mesh
    pitch_report, certify_report, out = cli_pitch_and_certify(tents_exe, path, until, field[0],
                                                              tmp_path)
    slab = tents.pitch(str(path), until=float(until), **field[1])
    report = tents.certify(slab)
    assert_same(pitch_report, certify_report, slab, report)
    # Bit for bit: the file the CLI wrote holds the module's vertices and simplices.
    written = tents.read_spacetime_mesh(out)
    assert np.array_equal(written.vertices, slab.vertices)
    assert np.array_equal(written.simplices, slab.simplices)


def test_same_as_cli_on_a_gmsh_mesh_box_mode(tents_exe, source_dir, gmsh, tmp_path):
    msh = mesh_with_gmsh(gmsh, source_dir / "meshes/geo/l_shape_graded.geo", tmp_path / "l.msh")
    pitch_report, certify_report, _ = cli_pitch_and_certify(tents_exe, msh, "0.25",
                                                            ["--slope", "1"], tmp_path)
    slab = tents.pitch(tents.read_space_mesh(msh), until=0.25, slope=1)
    report = tents.certify(slab)
    assert slab.mode == "box"  # Gmsh's L-shape is not acute: auto chose the box rule
    assert_same(pitch_report, certify_report, slab, report)


def test_certify_a_file_as_the_cli(tents_exe, source_dir, tmp_path):
    for name in ("one-third.stm", "one-third-plus.stm"):
        path = source_dir / "verify/certify/data" / name
        report_path = tmp_path / (name + ".json")
        done = run_cli(tents_exe, "certify", path, "--report", report_path, "-q", expect=None)
        cli = read_json(report_path)
        mine = tents.certify(str(path))
        cli.pop("lipschitz", None)
        assert mine == cli
        assert (done.returncode == 0) == mine["certified"]
