#pragma once
// The shared body of the reader targets. The readers' contract (readers.hpp): on any bytes
// they either return consistent data or throw tents::InputError; nothing else may escape
// (another exception type reaches std::terminate and aborts: a finding). Data that a
// reader accepts is then pushed one step further down the pipeline the CLI runs
// (SpaceMesh::build for space meshes, certify for space-time meshes), whose contract is
// the same: InputError or a result.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "check.hpp"
#include "tents/mesh/space_mesh.hpp"
#include "tents/meshes/readers.hpp"
#include "tents/number/error.hpp"
#include "tents/verify/certify.hpp"

namespace tents::fuzz {

inline bool ids_in_range(const std::vector<int>& ids, std::size_t vertices) {
  for (const int id : ids) {
    if (id < 0 || static_cast<std::size_t>(id) >= vertices) return false;
  }
  return true;
}

inline void check_space_data(const SpaceMeshData& mesh) {
  const int d = mesh.dimension;
  const std::size_t nv = mesh.vertex_count(), ns = mesh.simplex_count();
  require(d >= 1 && d <= 3, "space reader: dimension not 1..3");
  require(mesh.coordinates.size() == nv * d, "space reader: coordinates do not match the count");
  require(mesh.simplices.size() == ns * (d + 1), "space reader: simplices do not match the count");
  require(ids_in_range(mesh.simplices, nv), "space reader: vertex id out of range");
  require(!mesh.times || mesh.times->size() == nv, "space reader: times do not match vertices");
  require(!mesh.slopes || mesh.slopes->size() == nv, "space reader: slopes do not match vertices");
  if (mesh.slopes) {
    for (const Rational& s : *mesh.slopes) require(s > 0, "space reader: non-positive slope");
  }
}

inline void check_spacetime_data(const SpaceTimeMeshData& mesh) {
  const int n = mesh.space_dimension;
  const std::size_t nv = mesh.vertex_count(), ns = mesh.simplex_count();
  require(n >= 1 && n <= 3, "space-time reader: dimension not 1..3");
  require(mesh.coordinates.size() == nv * (n + 1), "space-time reader: coordinates vs count");
  require(mesh.simplices.size() == ns * (n + 2), "space-time reader: simplices vs count");
  require(ids_in_range(mesh.simplices, nv), "space-time reader: vertex id out of range");
  require(!mesh.slopes || mesh.slopes->size() == nv, "space-time reader: slopes vs vertices");
  require(!mesh.metrics || mesh.metrics->size() == nv * n * (n + 1) / 2,
          "space-time reader: metrics vs vertices");
  require(!mesh.tents || mesh.tents->size() == ns, "space-time reader: tents vs simplices");
}

// The CLI prints one line `error: FILE:LINE: message` (formats.md): no line breaks inside.
inline void check_message(const InputError& e) {
  const std::string message = e.what();
  // TENTS_FUZZ_MESSAGES=1 on a replay lists the messages a corpus reaches (for the unit
  // tests that name every bad-input class).
  if (std::getenv("TENTS_FUZZ_MESSAGES") != nullptr)
    std::fprintf(stderr, "message: %s\n", e.what());
  require(!message.empty(), "InputError without a message");
  require(message.find_first_of("\r\n") == std::string::npos, "InputError message spans lines");
  for (const char c : message) {
    require(c >= 0x20 && c < 0x7f, "InputError message holds a control or non-ASCII byte");
  }
  require(message.size() <= 403, "InputError message is longer than 400 characters + '...'");
}

// Invariants of every certificate, whatever the mesh.
inline void check_certificate(const verify::Certificate& c) {
  require(c.causal_faces + c.noncausal_faces == c.interior_faces,
          "certify: causal + non-causal != interior faces");
  require(c.k <= c.simplices && (c.simplices == 0 || c.k >= 1), "certify: k out of range");
  require(c.group_of.size() == static_cast<std::size_t>(c.simplices) &&
              c.level_of.size() == c.group_of.size(),
          "certify: per-simplex arrays have the wrong size");
  require(c.zero_volume <= c.simplices, "certify: more zero volumes than simplices");
  require(!c.acyclic || c.simplices == 0 || c.levels >= 1, "certify: acyclic without levels");
  require(
      c.certified == (c.simplices > 0 && c.zero_volume == 0 && c.nonconforming_faces == 0 &&
                      c.winding_faces == 0 && c.acyclic && c.k_ok.value_or(true) && c.coverage_ok.value_or(true)),
      "certify: verdict inconsistent with its parts");
}

template <class Reader>
int fuzz_space_reader(const std::uint8_t* data, std::size_t size, Reader reader) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const SpaceMeshData mesh = reader(in, "fuzz-input");
    check_space_data(mesh);
    // Non-acute first: it reaches the adjacency checks on meshes that are not acute.
    const SpaceMesh built = SpaceMesh::build(mesh, MeshOptions{false});
    require(built.measure() > 0, "SpaceMesh: a valid mesh with measure <= 0");
    SpaceMesh::build(mesh, MeshOptions{true});
  } catch (const InputError& e) {
    check_message(e);
  }
  return 0;
}

template <class Reader>
int fuzz_spacetime_reader(const std::uint8_t* data, std::size_t size, Reader reader) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const SpaceTimeMeshData mesh = reader(in, "fuzz-input");
    check_spacetime_data(mesh);
    verify::CertifyOptions options;
    if (!mesh.slopes) options.cones.push_back(verify::ExactCone::from_slope(Rational(1)));
    options.weld = size % 2 == 1;  // both paths, chosen by a property the fuzzer can vary
    check_certificate(verify::certify(mesh, options));
  } catch (const InputError& e) {
    check_message(e);
  }
  return 0;
}

}  // namespace tents::fuzz
