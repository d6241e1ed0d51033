#include "tents/render/scene.hpp"

#include <algorithm>
#include <array>
#include <map>

#include "tents/predicates/acute.hpp"
#include "tents/predicates/causal_face.hpp"

namespace tents::render {
namespace {

using ExactCone = verify::ExactCone;

// The cone at every vertex, as the certifier resolves them (it has checked them already).
std::vector<ExactCone> vertex_cones(const SpaceTimeMeshData& mesh,
                                    const verify::CertifyOptions& options) {
  const std::size_t vertices = mesh.vertex_count();
  std::vector<ExactCone> cones(vertices);
  if (!options.cones.empty()) {
    for (std::size_t v = 0; v < vertices; ++v)
      cones[v] = options.cones.size() == 1 ? options.cones[0] : options.cones[v];
    return cones;
  }
  const auto n = static_cast<std::size_t>(mesh.space_dimension);
  const std::size_t packed = n * (n + 1) / 2;
  for (std::size_t v = 0; v < vertices && mesh.slopes; ++v) {
    cones[v].slope = (*mesh.slopes)[v];
    if (mesh.metrics) {
      cones[v].isotropic = false;
      for (std::size_t i = 0; i < packed; ++i) cones[v].metric[i] = (*mesh.metrics)[v * packed + i];
    }
  }
  return cones;
}

// Each vertex's first vertex with the same coordinates (exactly).
std::vector<int> weld(const SpaceTimeMeshData& mesh) {
  const auto width = static_cast<std::size_t>(mesh.space_dimension) + 1;
  std::map<std::vector<Rational>, int> first;
  std::vector<int> id(mesh.vertex_count());
  for (std::size_t v = 0; v < id.size(); ++v) {
    std::vector<Rational> key(mesh.coordinates.begin() + static_cast<long>(v * width),
                              mesh.coordinates.begin() + static_cast<long>((v + 1) * width));
    id[v] = first.emplace(std::move(key), static_cast<int>(v)).first->second;
  }
  return id;
}

// The interior edges of a 1D x TIME mesh that are not causal at the cones of both ends,
// into scene->noncausal_faces and noncausal_simplex.
void noncausal_edges(const SpaceTimeMeshData& mesh, const std::vector<ExactCone>& cones,
                     SlabScene* scene) {
  const std::vector<int> id = weld(mesh);
  std::map<std::pair<int, int>, std::pair<int, long>> uses;  // count, a simplex
  for (std::size_t s = 0; s * 3 < mesh.simplices.size(); ++s) {
    for (int i = 0; i < 3; ++i) {
      int a = id[static_cast<std::size_t>(mesh.simplices[s * 3 + i])];
      int b = id[static_cast<std::size_t>(mesh.simplices[s * 3 + (i + 1) % 3])];
      if (a > b) std::swap(a, b);
      auto& use = uses.try_emplace({a, b}, 0, static_cast<long>(s)).first->second;
      ++use.first;
    }
  }
  for (const auto& [edge, use] : uses) {
    if (use.first != 2) continue;  // a boundary edge, or a non-conforming one the certifier reports
    const auto [a, b] = edge;
    FaceCoordinates<1, Rational> face;
    face.space = {{{mesh.coordinates[static_cast<std::size_t>(a) * 2]},
                   {mesh.coordinates[static_cast<std::size_t>(b) * 2]}}};
    face.time = {mesh.coordinates[static_cast<std::size_t>(a) * 2 + 1],
                 mesh.coordinates[static_cast<std::size_t>(b) * 2 + 1]};
    const std::array<ExactCone, 2> face_cones{cones[static_cast<std::size_t>(a)],
                                              cones[static_cast<std::size_t>(b)]};
    if (!face_is_causal<1, Rational, Rational>(face, std::span<const ExactCone>(face_cones))) {
      scene->noncausal_faces.push_back(a);
      scene->noncausal_faces.push_back(b);
      scene->noncausal_simplex.push_back(use.second);
    }
  }
}

}  // namespace

SlabScene slab_scene(const SpaceTimeMeshData& mesh, const verify::CertifyOptions& options,
                     const verify::Certificate& certificate) {
  SlabScene scene;
  scene.name = mesh.file;
  scene.n = mesh.space_dimension;
  scene.points.reserve(mesh.coordinates.size());
  for (const Rational& c : mesh.coordinates) scene.points.push_back(nearest_double(c));
  scene.simplices = mesh.simplices;
  scene.level = certificate.level_of;
  scene.group = certificate.group_of;
  if (mesh.tents) scene.tent = *mesh.tents;
  scene.levels = certificate.levels;
  scene.groups = certificate.groups;
  scene.k = certificate.k;
  scene.certified = certificate.certified;
  scene.noncausal_count = certificate.noncausal_faces;
  if (scene.n == 1) {
    noncausal_edges(mesh, vertex_cones(mesh, options), &scene);
    scene.noncausal_known = true;
  }
  return scene;
}

SpaceScene space_scene(const SpaceMeshData& mesh) {
  SpaceScene scene;
  scene.name = mesh.file;
  scene.n = mesh.dimension;
  for (const Rational& c : mesh.coordinates) scene.points.push_back(nearest_double(c));
  scene.simplices = mesh.simplices;
  const auto corners = static_cast<std::size_t>(mesh.dimension) + 1;
  const std::size_t elements = mesh.simplices.size() / corners;
  scene.non_acute.assign(elements, 0);
  if (mesh.dimension != 2) return scene;  // a segment is acute; 3D is not drawn
  for (std::size_t e = 0; e < elements; ++e) {
    SimplexPoints<2, Rational> p;
    for (std::size_t i = 0; i < 3; ++i) {
      const auto v = static_cast<std::size_t>(mesh.simplices[e * 3 + i]);
      p[i] = {mesh.coordinates[v * 2], mesh.coordinates[v * 2 + 1]};
    }
    scene.non_acute[e] = is_acute<2, Rational>(p) ? 0 : 1;
  }
  return scene;
}

}  // namespace tents::render
