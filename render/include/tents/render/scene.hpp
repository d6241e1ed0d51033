#pragma once
// The facts a picture shows, decided exactly before anything is drawn: levels and groups
// from the certifier's certificate, non-causal interior faces from the kernel's exact
// causality predicate at the same cones the certifier used, non-acute elements from the
// exact acuteness predicate. Only then are coordinates rounded to doubles, for drawing.

#include "tents/mesh/mesh_data.hpp"
#include "tents/render/pictures.hpp"
#include "tents/verify/certify.hpp"

namespace tents::render {

// `certificate` is verify::certify(mesh, options) (its per-simplex groups and levels);
// `options.cones` (or else the file's slopes and metrics) give the cones of the faces. In
// 1D x TIME every interior edge is decided (points with equal coordinates welded first, as
// the certifier does); in 2D only the certifier's count is kept.
SlabScene slab_scene(const SpaceTimeMeshData& mesh, const verify::CertifyOptions& options,
                     const verify::Certificate& certificate);

SpaceScene space_scene(const SpaceMeshData& mesh);

}  // namespace tents::render
