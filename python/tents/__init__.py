"""tents: space-time meshes by tent pitching (Üngör and Sheffer), every decision exact.

    import tents
    mesh = tents.read_space_mesh("square.msh")        # Gmsh, .sm, .off/.obj, or any meshio format
    slab = tents.pitch(mesh, until=1.0, slope=1.0)     # the whole slab, as `tents pitch` does
    report = tents.certify(slab)                       # the certifier's report, as a dict
    slab.write("slab.vtu")                             # .msh/.vtu/.stm here, other formats via meshio

python/README.md describes the API; the names of ngstents (TentSlab, PitchTents, GetNTents,
GetNLayers, MaxSlope) are there too.
"""

import json as _json
import os as _os

from . import _tents
from ._tents import (Cone, FieldError, InputError, InternalError, Pitcher, Proposal, Slab,
                     SpaceMesh, SpaceTimeMesh, Tent)
from .meshio_io import (from_meshio, read_meshio, slab_to_meshio, space_mesh_to_meshio,
                        spacetime_from_meshio)

__all__ = [
    "Cone", "FieldError", "InputError", "InternalError", "Pitcher", "Proposal", "Slab",
    "SpaceMesh", "SpaceTimeMesh", "Tent", "TentSlab", "certify", "from_meshio", "pitch",
    "read_space_mesh", "read_spacetime_mesh", "write_space_mesh",
]

# The formats the project's own readers and writers know (docs/formats.md); any other goes
# through meshio.
_SPACE_READ = (".msh", ".sm", ".off", ".obj", ".ply")
_SPACE_WRITE = (".msh", ".sm")
_SPACETIME_READ = (".msh", ".vtk", ".vtu", ".stm")
_SPACETIME_WRITE = (".msh", ".vtu", ".stm")


def _extension(path):
    return _os.path.splitext(str(path))[1].lower()


def _number(value, name):
    """A number as the command line reads it: a str as written (decimal or p/q), a float as
    the shortest decimal that is that float (0.1 is 1/10, as --slope 0.1 is)."""
    if value is None:
        return ""
    if isinstance(value, str):
        return value
    if isinstance(value, bool) or not isinstance(value, (int, float)) and not hasattr(value, "__float__"):
        raise InputError(f"error: {name}: expected a number, got {type(value).__name__}")
    return repr(float(value)) if not isinstance(value, int) else str(value)


def read_space_mesh(path, reader=None):
    """A space mesh from a file: the project's exact readers for .msh/.sm/.off/.obj/.ply,
    meshio for any other format (reader="meshio" forces it)."""
    path = _os.fspath(path)
    if reader == "meshio" or (reader is None and _extension(path) not in _SPACE_READ):
        return from_meshio(read_meshio(path), name=path)
    return _tents._read_space_mesh(path)


def write_space_mesh(mesh, path, writer=None, **meshio_options):
    """Writes a space mesh: .sm/.msh by the project's writer (exact), other formats by meshio
    (meshio_options go to meshio.write: file_format, binary, data_format, ...)."""
    path = _os.fspath(path)
    if writer == "meshio" or (writer is None and _extension(path) not in _SPACE_WRITE):
        space_mesh_to_meshio(mesh).write(path, **meshio_options)
    else:
        mesh.write(path)


def read_spacetime_mesh(path, reader=None):
    """A space-time mesh to certify: the project's readers for .msh/.vtk/.vtu/.stm (exact
    numbers), meshio for any other format."""
    path = _os.fspath(path)
    if reader == "meshio" or (reader is None and _extension(path) not in _SPACETIME_READ):
        return spacetime_from_meshio(read_meshio(path), name=path)
    return _tents._read_spacetime_mesh(path)


def _as_space_mesh(mesh):
    if isinstance(mesh, SpaceMesh):
        return mesh
    if isinstance(mesh, (str, _os.PathLike)):
        return read_space_mesh(mesh)
    if hasattr(mesh, "points") and hasattr(mesh, "cells"):  # a meshio.Mesh
        return from_meshio(mesh)
    raise InputError("error: mesh: expected a tents.SpaceMesh, a path or a meshio.Mesh")


def pitch(mesh, until, *, start=0.0, slope=None, wave_speed=None, field=None, cone=None,
          mode="auto", heuristic=None, split=False, erickson_eps="0.5",
          allow_non_acute=False, max_adjustments=64):
    """Pitches tents on `mesh` from t = start (or the mesh's initial front) up to `until`.

    The field, one of: slope (S everywhere), wave_speed (C: slope 1/C), field (a named
    field, "ramp:1,0.5", as --field), the mesh's per-vertex slopes, or cone: a Python
    function cone(vertex, x, t) -> slope or tents.Cone, asked at each apex (the tent-by-tent
    interface: the solver gives the cone once the apex is known). Without cone= it runs
    exactly what `tents pitch` runs and gives the same tents. Returns a TentSlab.
    """
    mesh = _as_space_mesh(mesh)
    heuristic = heuristic or ""  # "": tents pitch's default for the dimension
    if cone is not None:
        if slope is not None or wave_speed is not None or field is not None:
            raise InputError("error: cone: give either cone= or a field, not both")
        slab = _pitch_with_callback(mesh, until, cone, start=start, mode=mode,
                                    heuristic=heuristic, split=split,
                                    max_adjustments=max_adjustments)
    else:
        slab = _tents._pitch(mesh, float(until), float(start), _number(slope, "slope"),
                             _number(wave_speed, "wave_speed"), field or "", mode, heuristic,
                             bool(split), _number(erickson_eps, "erickson_eps"),
                             bool(allow_non_acute))
    return TentSlab._from_slab(slab)


def _pitch_with_callback(mesh, until, cone, *, start, mode, heuristic, split, max_adjustments):
    """Fig. 5's loop: propose a tent from its neighbours' cones, ask the solver for the cone
    at its apex, lower the apex until the tent is causal at that cone too (asking again at
    each new apex), commit."""
    points = mesh.points
    times = mesh.times
    initial = [cone(v, points[v], float(times[v]) if times is not None else float(start))
               for v in range(mesh.vertex_count)]
    pitcher = Pitcher(mesh, float(until), initial, start=float(start), mode=mode,
                      heuristic=heuristic, split=split, max_adjustments=max_adjustments)
    while True:
        tent = pitcher.propose()
        if tent is None:
            break
        committed = False
        for _ in range(max_adjustments + 1):
            c = cone(tent.base, points[tent.base], tent.apex)
            if pitcher.satisfies(tent, c):
                pitcher.commit(tent, c)
                committed = True
                break
            if not pitcher.adjust(tent, c):
                break
        if not committed:
            pitcher.set_aside(tent.base)
    slab = pitcher.slab()
    if not slab.completed:
        raise InputError(f"error: {mesh.name}: the front got stuck before t = {until}: no apex "
                         "above a stuck base is causal at the cone the callback gives there")
    return slab


def certify(mesh, *, k=None, domain=None, t0=None, t1=None, domain_volume=None, slope=None,
            wave_speed=None, field=None, numbers="exact", weld=True, lipschitz=None,
            coverage=True):
    """Certifies a slab or a space-time mesh; returns the report `tents certify --report`
    writes, as a dict ("certified", "k", "levels", "total_volume", ...).

    A TentSlab (or tents.Slab) is certified as `tents pitch --certify` does: with the cones
    it carries, K = the largest star of its space mesh (k= to choose) and, with coverage,
    the proof that it covers its space mesh from its initial front to its end exactly once.
    A path or a SpaceTimeMesh is certified as `tents certify` does, with its options:
    k (--k), domain (--domain: a SpaceMesh or a path), t0/t1, domain_volume, slope/
    wave_speed/field (the cones, else the file's), numbers, weld, lipschitz.
    """
    if isinstance(mesh, TentSlab):
        mesh = mesh._slab
    if isinstance(mesh, Slab):
        text = _tents._certify_slab(mesh, k, bool(coverage), numbers)
    else:
        if isinstance(mesh, (str, _os.PathLike)):
            mesh = read_spacetime_mesh(mesh)
        elif not isinstance(mesh, SpaceTimeMesh):
            mesh = spacetime_from_meshio(mesh)
        if domain is not None and not isinstance(domain, SpaceMesh):
            domain = read_space_mesh(domain)
        text = _tents._certify_mesh(mesh, domain, k, _number(t0, "t0"), _number(t1, "t1"),
                                    _number(domain_volume, "domain_volume"),
                                    _number(slope, "slope"), _number(wave_speed, "wave_speed"),
                                    field or "", numbers, bool(weld),
                                    _number(lipschitz, "lipschitz"))
    return _json.loads(text)


class TentSlab:
    """A slab of tents, in ngstents' words: TentSlab(mesh, method="auto"), then
    PitchTents(dt, ...), GetNTents(), GetNLayers(), MaxSlope(), GetTent(i). tents.pitch
    returns one already pitched. The arrays (vertices, simplices, tent_ids, levels, ...) are
    read-only NumPy views of the kernel's output.
    """

    def __init__(self, mesh, method="auto", heuristic="lowest-apex", **field):
        self._mesh = _as_space_mesh(mesh)
        self._method = method
        self._heuristic = heuristic
        self._field = dict(field)
        self._slab = None

    @classmethod
    def _from_slab(cls, slab):
        self = cls.__new__(cls)
        self._mesh = slab.space_mesh
        self._method = slab.mode
        self._heuristic = "lowest-apex"
        self._field = {}
        self._slab = slab
        return self

    # ngstents' set-up calls.
    def SetMaxWavespeed(self, c):
        """The wave speed c everywhere (slope 1/c)."""
        self._field = {"wave_speed": c}

    def PitchTents(self, dt, local_ct=False, global_ct=1.0, **options):
        """Pitches the slab from t = 0 (or the mesh's front) to dt. local_ct and global_ct,
        ngstents' safety factors, are not needed: every apex is the largest causal double;
        a global_ct other than 1 is refused rather than ignored."""
        if global_ct != 1.0:
            raise InputError("error: global_ct: tents needs no safety factor (every apex is "
                             "decided exactly); leave it at 1")
        del local_ct
        arguments = dict(self._field)
        arguments.update(options)
        arguments.setdefault("mode", self._method)
        arguments.setdefault("heuristic", self._heuristic)
        self._slab = pitch(self._mesh, dt, **arguments)._slab
        return self._slab.completed

    def _pitched(self):
        if self._slab is None:
            raise InputError("error: TentSlab: not pitched yet (call PitchTents)")
        return self._slab

    def GetNTents(self):
        return self._pitched().GetNTents()

    def GetNLayers(self):
        return self._pitched().GetNLayers()

    def MaxSlope(self):
        return self._pitched().MaxSlope()

    def GetTent(self, i):
        return self._pitched().GetTent(i)

    def GetSlabHeight(self):
        slab = self._pitched()
        return slab.until - slab.start

    def tents(self):
        """Every tent, in the order they were pitched (a valid solve order)."""
        slab = self._pitched()
        return [slab.tent(i) for i in range(slab.tent_count)]

    def certify(self, **options):
        return certify(self, **options)

    def write(self, path, writer=None, numbers=None, vtu_encoding="base64", **meshio_options):
        """.msh (Gmsh 4.1), .vtu (VTK XML, "tent" and "level" as cell data) and .stm (native)
        through the project's exact writers (numbers: "hex" or "decimal"; vtu_encoding:
        "base64" or "ascii", as tents pitch --numbers / --vtu-encoding); any other format
        through meshio (writer="meshio" forces it; meshio_options go to meshio.write), with
        the same cell data and "slope" as point data."""
        path = _os.fspath(path)
        if writer == "meshio" or (writer is None and _extension(path) not in _SPACETIME_WRITE):
            slab_to_meshio(self._pitched()).write(path, **meshio_options)
        else:
            self._pitched()._write(path, numbers or "", vtu_encoding)

    def to_meshio(self):
        return slab_to_meshio(self._pitched())

    @property
    def mesh(self):
        return self._mesh

    def __getattr__(self, name):
        # vertices, simplices, tent_ids, levels, k, n_levels, stats, tent(i), ...
        if name.startswith("_"):
            raise AttributeError(name)
        return getattr(self._pitched(), name)

    def __repr__(self):
        if self._slab is None:
            return f"<tents.TentSlab on {self._mesh!r}, not pitched>"
        return repr(self._slab).replace("tents.Slab", "tents.TentSlab")


# ngstents spells the time-slab this way too.
def PitchTents(mesh, dt, **options):
    """ngstents-style: a TentSlab on `mesh` pitched up to dt."""
    return pitch(mesh, dt, **options)
