"""The tent-by-tent interface: a Python function gives the cone at each apex."""

import numpy as np
import pytest

import tents


def interval(n=10):
    return tents.SpaceMesh(np.linspace(0.0, 1.0, n + 1), [[i, i + 1] for i in range(n)])


def test_constant_cone_callback_gives_the_fields_tents():
    mesh = interval()
    calls = []

    def cone(vertex, x, t):
        calls.append((vertex, float(x[0]), t))
        return 0.5

    slab = tents.pitch(mesh, until=1.0, cone=cone)
    field = tents.pitch(mesh, until=1.0, slope=0.5)
    assert np.array_equal(slab.vertices, field.vertices)
    assert np.array_equal(slab.simplices, field.simplices)
    assert slab.GetNTents() == field.GetNTents() and slab.GetNLayers() == field.GetNLayers()
    # Asked once per initial vertex and once per tent (a constant cone never lowers an apex).
    assert len(calls) == mesh.vertex_count + slab.GetNTents()
    assert tents.certify(slab)["certified"]


def test_varying_cone_in_space_and_time_certifies():
    mesh = interval(16)
    seen = set()

    def cone(vertex, x, t):
        seen.add(vertex)
        # Slower on the right and as time goes on: apexes get lowered for their own cone.
        return tents.Cone(slope=1.0 / (1.0 + x[0] + t))

    slab = tents.pitch(mesh, until=1.0, cone=cone)
    report = tents.certify(slab)
    assert report["certified"], report
    assert seen == set(range(mesh.vertex_count))
    assert slab.stats["adjustments"] > 0  # the cone at the apex was stricter than proposed
    assert report["total_volume"]["exact"] == "1"
    # Every vertex carries the cone the callback gave at its own (x, t).
    v = np.asarray(slab.vertices)
    assert np.allclose(slab.slope, 1.0 / (1.0 + v[:, 0] + v[:, 1]), rtol=0, atol=0)


def test_pitcher_by_hand():
    mesh = interval(4)
    pitcher = tents.Pitcher(mesh, 0.5, [1.0] * mesh.vertex_count)
    count = refused = 0
    while (tent := pitcher.propose()) is not None:
        assert tent.bottom < tent.apex <= 0.5
        assert pitcher.satisfies(tent, 1.0)
        refused += not pitcher.satisfies(tent, 1e-9)  # a far stricter cone at the apex
        pitcher.commit(tent, 1.0)
        count += 1
    assert pitcher.finished()
    assert refused > 0  # at least the tents rising from the flat front
    slab = pitcher.slab()
    assert slab.GetNTents() == count > 0
    with pytest.raises(tents.InputError, match="^error: Pitcher: the slab was taken"):
        pitcher.propose()


def test_commit_without_adjusting_is_an_error_not_a_crash():
    mesh = interval(4)
    pitcher = tents.Pitcher(mesh, 1.0, [1.0] * mesh.vertex_count)
    tent = pitcher.propose()
    with pytest.raises(tents.InputError, match="^error: commit: .*not causal"):
        pitcher.commit(tent, 1e-6)
    assert pitcher.adjust(tent, 1e-6)
    pitcher.commit(tent, 1e-6)


def test_callback_errors_propagate():
    mesh = interval(4)

    def broken(vertex, x, t):
        raise ZeroDivisionError("the solver's own bug")

    with pytest.raises(ZeroDivisionError, match="the solver's own bug"):
        tents.pitch(mesh, until=1.0, cone=broken)
    with pytest.raises(tents.FieldError, match="^error: field: "):
        tents.pitch(mesh, until=1.0, cone=lambda v, x, t: -1.0)
    with pytest.raises(tents.FieldError, match="a cone is a number"):
        tents.pitch(mesh, until=1.0, cone=lambda v, x, t: "steep")
