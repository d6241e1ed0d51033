"""NumPy in and out: space meshes from arrays, slabs as read-only views (no copies)."""

import numpy as np
import pytest

import tents


def unit_interval(n=10):
    points = np.linspace(0.0, 1.0, n + 1)
    cells = np.array([[i, i + 1] for i in range(n)])
    return points, cells


def test_space_mesh_round_trip_1d():
    points, cells = unit_interval()
    mesh = tents.SpaceMesh(points, cells)
    assert mesh.dimension == 1
    assert mesh.vertex_count == 11 and mesh.simplex_count == 10
    assert np.array_equal(mesh.points[:, 0], points)  # every double kept exactly
    assert np.array_equal(mesh.cells, cells)
    assert mesh.measure == "1"  # exact: 0.1 steps of linspace still sum to the whole
    assert mesh.acute


def test_space_mesh_round_trip_2d_with_times_and_slopes():
    points = np.array([[0.0, 0.0], [1.0, 0.0], [0.5, 0.75], [1.5, 0.75]])
    cells = np.array([[0, 1, 2], [1, 3, 2]], dtype=np.int32)
    times = np.array([0.0, 0.125, 0.0, 0.25])
    slopes = np.array([1.0, 0.5, 2.0, 1.0])
    mesh = tents.SpaceMesh(points, cells, times=times, slopes=slopes)
    assert np.array_equal(mesh.points, points)
    assert np.array_equal(mesh.cells, cells)
    assert np.array_equal(mesh.times, times)
    assert np.array_equal(mesh.slopes, slopes)
    assert mesh.measure == "3/4"  # exact: 0.75 is a double


def test_slab_arrays_are_read_only_views():
    mesh = tents.SpaceMesh(*unit_interval())
    slab = tents.pitch(mesh, until=1.0, slope=1.0)
    v = slab.vertices
    assert v.shape == (v.shape[0], 2) and v.dtype == np.float64
    s = slab.simplices
    assert s.shape[1] == 3 and s.dtype == np.int64
    assert slab.tent_ids.shape == (s.shape[0],) and slab.levels.shape == (s.shape[0],)
    # Views of the kernel's output: the same memory each time, not owned, not writable.
    assert not v.flags.owndata and not v.flags.writeable
    assert np.shares_memory(v, slab.vertices)
    with pytest.raises(ValueError):
        v[0, 0] = 5.0
    # The views keep the slab alive.
    ids = slab.tent_ids
    del slab
    assert ids.max() >= 0 and int(ids[-1]) == ids.max()


def test_slab_tents_agree_with_arrays():
    mesh = tents.SpaceMesh(*unit_interval())
    slab = tents.pitch(mesh, until=1.0, slope=1.0)
    assert slab.GetNTents() == slab.tent_count == slab.stats["tents"] > 0
    assert slab.GetNLayers() == slab.n_levels == slab.stats["levels"]
    assert slab.k == slab.stats["k"]
    for i in (0, slab.tent_count // 2, slab.tent_count - 1):
        tent = slab.tent(i)
        first, end = tent.simplices
        assert np.all(slab.tent_ids[first:end] == i)
        assert np.all(slab.levels[first:end] == tent.level)
        assert slab.vertices[tent.top_vertex, 1] == tent.top == tent.ttop
        assert slab.vertices[tent.bottom_vertex, 1] == tent.bottom == tent.tbot
        assert tent.vertex == tent.base and tent.els == tent.elements
        # Every dependency was pitched before, on a lower level.
        for d in tent.dependencies:
            assert d < i and slab.tent(d).level < tent.level
    with pytest.raises(IndexError):
        slab.tent(slab.tent_count)
    # MaxSlope: no top face steeper than the cone (slope 1, up to rounding).
    assert 0 < slab.MaxSlope() <= 1.0 + 1e-12


def test_spacetime_mesh_from_slab_arrays_certifies_the_same():
    mesh = tents.SpaceMesh(*unit_interval())
    slab = tents.pitch(mesh, until=0.5, slope=1.0)
    own = tents.certify(slab)
    again = tents.certify(tents.SpaceTimeMesh(slab.vertices, slab.simplices,
                                              slopes=slab.slope / slab.speed),
                          domain=mesh, t0=0, t1=0.5)
    assert own["certified"] and again["certified"]
    for key in ("k", "levels", "groups", "simplices"):
        assert own[key] == again[key]
    assert own["total_volume"]["exact"] == again["total_volume"]["exact"] == "1/2"
