// The compiled part of the Python module `tents` (python/README.md); python/tents/__init__.py
// re-exports it with the meshio interface and the ngstents names.

#include "bindings.hpp"

PYBIND11_MODULE(_tents, m) {
  m.doc() = "tents: space-time meshes by tent pitching with exact predicates (compiled part)";
  tents::python::bind_errors(m);
  tents::python::bind_space_mesh(m);
  tents::python::bind_slab(m);
  tents::python::bind_pitch(m);
  tents::python::bind_certify(m);
}
