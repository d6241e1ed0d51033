// ngstents' rules on the meshes shipped in meshes/data: every slab reaches T, every simplex
// positively oriented, every outer face causal.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tents/field/cone_field.hpp"
#include "tents/meshes/readers.hpp"
#include "tents/pitch/pitch_slab.hpp"
#include "test_meshes.hpp"

namespace tents {
namespace {

using testing::CollectingSink;

// Exact checks of a pitched slab (CollectingSink::first_invalid_simplex).
template <int Dim>
void expect_causal_outer_faces(const CollectingSink& sink) {
  ASSERT_FALSE(sink.simplices.empty());
  EXPECT_EQ(sink.first_invalid_simplex<Dim>(), -1);
}

TEST(NgstentsBundledMeshes, EveryMeshReachesTheEnd) {
  const std::string dir = TENTS_MESHES_DATA_DIR;
  for (const char* name : {"interval-10.sm", "strip-equilateral.sm", "strip-equilateral.msh",
                           "hexagon.off", "icosahedron-star.sm"}) {
    const SpaceMeshData data = read_space_mesh(dir + "/" + name);
    MeshOptions mesh_options;
    mesh_options.require_acute = false;
    const SpaceMesh mesh = SpaceMesh::build(data, mesh_options);
    for (ProgressMode mode : {ProgressMode::ngstents_edge, ProgressMode::ngstents_vol}) {
      for (const char* spec : {"", "sine:0.8,0.3,1"}) {
        const auto field = *spec ? named_field(spec) : wave_speed_field(2.0);
        PitchOptions options;
        options.end_time = 1.0;
        options.mode = mode;
        CollectingSink sink;
        sink.dimension = mesh.dimension();
        const SlabResult r = pitch_slab(mesh, *field, {}, 0.0, options, sink);
        EXPECT_TRUE(r.completed) << name << " " << progress_mode_name(mode) << " " << spec << ": "
                                 << describe_stuck_details(r);
        switch (mesh.dimension()) {
          case 1:
            expect_causal_outer_faces<1>(sink);
            break;
          case 2:
            expect_causal_outer_faces<2>(sink);
            break;
          default:
            expect_causal_outer_faces<3>(sink);
        }
      }
    }
  }
}

}  // namespace
}  // namespace tents
