"""Meshes through meshio (any format it knows): space meshes in, space and space-time meshes
in and out. The names of the data are the project's own VTU writer's: point data "slope"
(and "speed"), cell data "tent" and "level" (docs/formats.md).
"""

import numpy as _np

from ._tents import InputError, SpaceMesh, SpaceTimeMesh

# meshio's cell type of a simplex in each dimension.
_SIMPLEX = {1: "line", 2: "triangle", 3: "tetra"}
_DIMENSION = {name: d for d, name in _SIMPLEX.items()}


def read_meshio(path):
    import meshio  # Debian python3-meshio; only needed here
    try:
        return meshio.read(path)
    except Exception as e:  # meshio's own errors name no line: say which file
        raise InputError(f"error: {path}: meshio cannot read it: {e}") from None


def _simplices(mesh, name, dimensions):
    """The cells of the highest simplex dimension in `dimensions` (lower ones, such as a
    Gmsh file's boundary lines, are the mesh's boundary and are dropped)."""
    found = [(b.type, b.data) for b in mesh.cells if b.type in _DIMENSION]
    found = [(t, c) for t, c in found if _DIMENSION[t] in dimensions]
    if not found:
        kinds = sorted({b.type for b in mesh.cells}) or ["none"]
        raise InputError(f"error: {name}: no simplices ({', '.join(_SIMPLEX.values())}) in the "
                         f"mesh; its cells are: {', '.join(kinds)}")
    top = max(_DIMENSION[t] for t, _ in found)
    cells = _np.concatenate([c for t, c in found if _DIMENSION[t] == top])
    return top, _np.ascontiguousarray(cells, dtype=_np.int64)


def _point_data(mesh, *names):
    for n in names:
        if n in mesh.point_data:
            return _np.asarray(mesh.point_data[n], dtype=float).reshape(-1)
    return None


def _cell_data(mesh, cell_type, *names):
    for n in names:
        if n in mesh.cell_data:
            blocks = [d for b, d in zip(mesh.cells, mesh.cell_data[n]) if b.type == cell_type]
            if blocks:
                return _np.concatenate(blocks).astype(_np.int64).reshape(-1)
    return None


def _coordinates(points, dimension, name):
    """The first `dimension` columns; the others must be exactly 0 (meshio pads to 3D)."""
    points = _np.asarray(points, dtype=float)
    if points.ndim == 1:
        points = points.reshape(-1, 1)
    if points.shape[1] < dimension:
        raise InputError(f"error: {name}: {points.shape[1]} coordinates per point, "
                         f"{dimension} needed")
    extra = points[:, dimension:]
    if extra.size and _np.any(extra != 0):
        raise InputError(f"error: {name}: the points have non-zero coordinates beyond the "
                         f"mesh's dimension {dimension} (a surface in 3D is not a space mesh)")
    return _np.ascontiguousarray(points[:, :dimension])


def from_meshio(mesh, name=None):
    """A tents.SpaceMesh from a meshio.Mesh: its highest-dimensional simplices (lines,
    triangles or tetrahedra); point data "times" (the initial front) and "slope" kept."""
    name = name or "<meshio>"
    dimension, cells = _simplices(mesh, name, (1, 2, 3))
    points = _coordinates(mesh.points, dimension, name)
    return SpaceMesh(points, cells, name=name, times=_point_data(mesh, "times", "time"),
                     slopes=_point_data(mesh, "slope", "slopes"))


def _padded(points):
    out = _np.zeros((points.shape[0], 3))
    out[:, :points.shape[1]] = points
    return out


def space_mesh_to_meshio(mesh):
    import meshio
    point_data = {}
    if mesh.times is not None:
        point_data["times"] = mesh.times
    if mesh.slopes is not None:
        point_data["slope"] = mesh.slopes
    return meshio.Mesh(_padded(mesh.points), [(_SIMPLEX[mesh.dimension], mesh.cells)],
                       point_data=point_data)


def slab_to_meshio(slab):
    """A pitched slab as a meshio.Mesh: 1D x time as triangles in (x, t, 0), 2D x time as
    tetrahedra in (x, y, t); cell data "tent" and "level", point data "slope"."""
    import meshio
    n = slab.dimension
    if n > 2:
        raise InputError("error: meshio: a 3D x time slab has 4D simplices, which meshio's "
                         "formats cannot hold; write .stm")
    return meshio.Mesh(_padded(_np.asarray(slab.vertices)),
                       [(_SIMPLEX[n + 1], _np.asarray(slab.simplices))],
                       point_data={"slope": _np.asarray(slab.slope) / _np.asarray(slab.speed)},
                       cell_data={"tent": [_np.asarray(slab.tent_ids)],
                                  "level": [_np.asarray(slab.levels)]})


def spacetime_from_meshio(mesh, name=None):
    """A tents.SpaceTimeMesh (to certify) from a meshio.Mesh: triangles in (x, t) for
    1D x time, or tetrahedra in (x, y, t) for 2D x time; point data "slope" the cones."""
    name = name or "<meshio>"
    top, cells = _simplices(mesh, name, (2, 3))
    points = _coordinates(mesh.points, top, name)
    return SpaceTimeMesh(points, cells, slopes=_point_data(mesh, "slope", "slopes"),
                         tent_ids=_cell_data(mesh, _SIMPLEX[top], "tent", "tent_id"), name=name)
