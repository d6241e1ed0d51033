"""Bad input raises a Python exception with the command line's `error: FILE:LINE: ...`
text; nothing crashes."""

import numpy as np
import pytest

import tents


def test_bad_file_names_file_and_line(tmp_path):
    path = tmp_path / "bad.msh"
    path.write_text("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 2 1 x\n")
    with pytest.raises(tents.InputError, match=rf"^error: {path}:\d+: "):
        tents.read_space_mesh(path)
    with pytest.raises(ValueError):  # InputError is a ValueError
        tents.read_space_mesh(path)


def test_missing_file():
    with pytest.raises(tents.InputError, match=r"^error: /nonexistent/mesh.sm"):
        tents.read_space_mesh("/nonexistent/mesh.sm")
    with pytest.raises(tents.InputError, match=r"^error: /nonexistent/slab.stm"):
        tents.certify("/nonexistent/slab.stm")


def test_bad_line_in_native_file(tmp_path):
    path = tmp_path / "bad.sm"
    good = (tents.SpaceMesh(np.array([0.0, 1.0]), np.array([[0, 1]])))
    good.write(path)
    text = path.read_text().splitlines()
    # Spoil the last line (a simplex) with an index out of range.
    text[-1] = "0 7"
    path.write_text("\n".join(text) + "\n")
    with pytest.raises(tents.InputError, match=rf"^error: {path}:{len(text)}: "):
        tents.read_space_mesh(path)


def test_bad_arrays():
    with pytest.raises(tents.InputError, match=r"^error: <arrays>: simplex 0 names vertex 5"):
        tents.SpaceMesh(np.array([0.0, 1.0]), np.array([[0, 5]]))
    with pytest.raises(tents.InputError, match=r"^error: <arrays>: coordinate 1 is not finite"):
        tents.SpaceMesh(np.array([0.0, np.nan]), np.array([[0, 1]]))
    with pytest.raises(tents.InputError, match=r"^error: <arrays>: cells must be"):
        tents.SpaceMesh(np.array([[0.0, 0.0], [1.0, 0.0]]), np.array([[0, 1]]))
    with pytest.raises(tents.InputError, match=r"^error: <arrays>: .*duplicate|^error: <arrays>: .*degenerate"):
        tents.SpaceMesh(np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]), np.array([[0, 1, 2]]))


def test_non_acute_in_paper_mode():
    mesh = tents.SpaceMesh(np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]]),
                           np.array([[0, 1, 2], [1, 3, 2]]), name="square")
    assert not mesh.acute
    with pytest.raises(tents.InputError, match=r"^error: square.*not acute.*mode='box'"):
        tents.pitch(mesh, until=1.0, slope=1.0, mode="paper")
    assert tents.pitch(mesh, until=1.0, slope=1.0).mode == "box"  # auto


def test_bad_options():
    mesh = tents.SpaceMesh(np.array([0.0, 1.0]), np.array([[0, 1]]))
    with pytest.raises(tents.InputError, match=r"^error: mode: unknown mode 'fast'"):
        tents.pitch(mesh, until=1.0, slope=1.0, mode="fast")
    with pytest.raises(tents.InputError, match=r"^error: until: the slab end must lie above"):
        tents.pitch(mesh, until=0.0, slope=1.0)
    with pytest.raises(tents.InputError, match=r"^error: --slope: '-1.0' is not a positive"):
        tents.pitch(mesh, until=1.0, slope=-1.0)
    with pytest.raises(tents.InputError, match=r"^error: --field: "):
        tents.pitch(mesh, until=1.0, field="nonsense:1")
    with pytest.raises(tents.InputError, match=r"^error: split: "):
        tents.pitch(tents.SpaceMesh(np.array([[0.0, 0.0], [1.0, 0.0], [0.5, 0.8]]),
                                    np.array([[0, 1, 2]])), until=1.0, slope=1.0, split=True)
    with pytest.raises(tents.InputError, match=r"^error: k: "):
        slab = tents.pitch(mesh, until=1.0, slope=1.0)
        tents.certify(tents.SpaceTimeMesh(slab.vertices, slab.simplices), k=-1, slope=1)


def test_certify_without_cones_is_an_error():
    mesh = tents.SpaceMesh(np.array([0.0, 1.0]), np.array([[0, 1]]))
    slab = tents.pitch(mesh, until=1.0, slope=1.0)
    with pytest.raises(tents.InputError, match=r"^error: "):
        tents.certify(tents.SpaceTimeMesh(slab.vertices, slab.simplices))
