"""Interoperability through meshio: space meshes written by meshio in several formats read
back by tents, and slabs written through meshio certified again."""

import meshio
import numpy as np
import pytest

import tents


def square_mesh():
    """The strip of equilateral-ish triangles the project ships, as arrays."""
    points = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [0.5, 0.75], [1.5, 0.75],
                       [2.5, 0.75]])
    cells = np.array([[0, 1, 3], [1, 4, 3], [1, 2, 4], [2, 5, 4]])
    return points, cells


# Formats meshio writes without extra packages (no h5py, netCDF4).
FORMATS = [".msh", ".vtu", ".vtk", ".xdmf", ".obj", ".off", ".ply", ".mesh", ".stl"]


@pytest.mark.parametrize("extension", FORMATS)
def test_space_mesh_through_meshio(tmp_path, extension):
    points, cells = square_mesh()
    path = tmp_path / f"space{extension}"
    kwargs = {}
    if extension == ".msh":
        kwargs = {"file_format": "gmsh22", "binary": False}  # a format tents reads itself too
    elif extension == ".xdmf":
        kwargs = {"data_format": "XML"}
    meshio.write_points_cells(str(path), np.c_[points, np.zeros(len(points))],
                              [("triangle", cells)], **kwargs)
    # Through meshio explicitly, and by extension (the project's reader for .msh/.obj/...).
    for reader in ("meshio", None):
        mesh = tents.read_space_mesh(path, reader=reader)
        assert mesh.dimension == 2
        assert mesh.simplex_count == 4
        order = np.lexsort(mesh.points.T)
        assert np.allclose(mesh.points[order], points[np.lexsort(points.T)], rtol=0, atol=1e-6)
        assert float(mesh.measure.split("/")[0]) > 0


def test_space_mesh_write_read(tmp_path):
    points, cells = square_mesh()
    mesh = tents.SpaceMesh(points, cells)
    for name in ("a.sm", "a.msh", "a.vtu", "a.xdmf"):
        options = {"data_format": "XML"} if name.endswith(".xdmf") else {}  # no h5py needed
        tents.write_space_mesh(mesh, tmp_path / name, **options)
        back = tents.read_space_mesh(tmp_path / name)
        assert np.array_equal(back.points, points), name
        assert np.array_equal(back.cells, cells), name
        assert back.measure == mesh.measure == "3/2"


def test_meshio_object_and_1d(tmp_path):
    m = meshio.Mesh(np.array([[0.0, 0, 0], [0.5, 0, 0], [1.0, 0, 0]]),
                    [("vertex", np.array([[0]])), ("line", np.array([[0, 1], [1, 2]]))])
    mesh = tents.from_meshio(m)
    assert mesh.dimension == 1 and mesh.simplex_count == 2
    slab = tents.pitch(m, until=1.0, slope=1.0)  # a meshio.Mesh is accepted directly
    assert tents.certify(slab)["certified"]


def test_surface_in_3d_is_refused():
    m = meshio.Mesh(np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 1.0]]), [("triangle", [[0, 1, 2]])])
    with pytest.raises(tents.InputError, match=r"^error: <meshio>: .*beyond the mesh's dimension"):
        tents.from_meshio(m)


@pytest.mark.parametrize("extension", [".vtu", ".vtk", ".xdmf"])
def test_slab_through_meshio_certifies_again(tmp_path, extension):
    points, cells = square_mesh()
    mesh = tents.SpaceMesh(points, cells)
    slab = tents.pitch(mesh, until=0.5, slope=1.0)
    report = tents.certify(slab)
    path = tmp_path / f"slab{extension}"
    slab.write(path, writer="meshio", **({"data_format": "XML"} if extension == ".xdmf" else {}))
    m = meshio.read(str(path))
    assert "tent" in m.cell_data and "slope" in m.point_data
    back = tents.read_spacetime_mesh(path, reader="meshio")
    assert np.array_equal(back.tent_ids, slab.tent_ids)
    again = tents.certify(back, domain=mesh, t0=0, t1=0.5)
    assert again["certified"]
    for key in ("k", "levels", "simplices"):
        assert again[key] == report[key]
    assert again["total_volume"]["exact"] == report["total_volume"]["exact"] == "3/4"


def test_slab_project_writers_read_by_meshio(tmp_path):
    points, cells = square_mesh()
    slab = tents.pitch(tents.SpaceMesh(points, cells), until=0.5, slope=1.0)
    slab.write(tmp_path / "slab.vtu")  # the project's writer (base64, exact)
    m = meshio.read(str(tmp_path / "slab.vtu"))
    assert np.array_equal(m.points, np.asarray(slab.vertices))
    assert np.array_equal(m.cells_dict["tetra"], np.asarray(slab.simplices))
    assert np.array_equal(m.cell_data["tent"][0], np.asarray(slab.tent_ids))
    assert np.array_equal(m.cell_data["level"][0], np.asarray(slab.levels))
