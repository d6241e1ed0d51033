// The certifier at scale: the face table gathered vertex by vertex keeps the order of one
// global sort, a uniform per-vertex cone is kept once with the same messages, and the
// parallel run (oneTBB) gives the same report as one thread, violations included.

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "fast_orientation.hpp"
#include "internal.hpp"
#include "test_meshes.hpp"

#ifdef TENTS_CERTIFY_TBB
#include <tbb/global_control.h>
#endif

namespace tents::verify {
namespace {

using namespace testing;

// Tents on the m x m square lattice split along (1, 1): the vertices of colour (i + j) mod 3
// rise together by 1/8 each round (bench_certify.cpp explains why all tops are causal).
SpaceTimeMeshData lattice_tents(int m, int rounds) {
  SpaceTimeMeshData mesh;
  mesh.space_dimension = 2;
  const auto add_vertex = [&](int i, int j, const Rational& t) {
    mesh.coordinates.insert(mesh.coordinates.end(), {Rational(i), Rational(j), t});
    mesh.vertex_lines.push_back(static_cast<long>(mesh.vertex_lines.size()) + 3);
    return static_cast<int>(mesh.vertex_lines.size()) - 1;
  };
  std::vector<int> current(m * m);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) current[i * m + j] = add_vertex(i, j, Rational(0));
  }
  const int star[6][4] = {{1, 0, 1, 1},    {1, 1, 0, 1},    {0, 1, -1, 0},
                          {-1, 0, -1, -1}, {-1, -1, 0, -1}, {0, -1, 1, 0}};
  for (int round = 0; round < rounds; ++round) {
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < m; ++j) {
        if ((i + j) % 3 != round % 3) continue;
        const int base = current[i * m + j];
        const int apex = add_vertex(i, j, Rational(round + 1, 8));
        for (const auto& t : star) {
          const int i1 = i + t[0], j1 = j + t[1], i2 = i + t[2], j2 = j + t[3];
          if (std::min({i1, j1, i2, j2}) < 0 || std::max({i1, j1, i2, j2}) >= m) continue;
          mesh.simplices.insert(mesh.simplices.end(),
                                {base, apex, current[i1 * m + j1], current[i2 * m + j2]});
          mesh.simplex_lines.push_back(static_cast<long>(mesh.simplex_lines.size()) + 1);
        }
        current[i * m + j] = apex;
      }
    }
  }
  return mesh;
}

// Raised apexes (non-causal faces, a large group), a dropped simplex (a hole: winding and
// open boundary), a duplicated one (a face in three simplices).
SpaceTimeMeshData broken_lattice() {
  SpaceTimeMeshData mesh = lattice_tents(40, 6);
  for (const std::size_t v : {2000u, 3000u, 4000u}) {  // apexes of later rounds
    mesh.coordinates.at(v * 3 + 2) += Rational(1, 2);
  }
  mesh.simplices.erase(mesh.simplices.begin() + 4 * 5000, mesh.simplices.begin() + 4 * 5001);
  mesh.simplex_lines.pop_back();
  const std::vector<int> copy(mesh.simplices.begin() + 4 * 7000, mesh.simplices.begin() + 4 * 7001);
  mesh.simplices.insert(mesh.simplices.end(), copy.begin(), copy.end());
  mesh.simplex_lines.push_back(0);
  return mesh;
}

CertifyOptions broken_options() {
  CertifyOptions options = wave_speed_one();
  options.max_group = 3;  // below k: the largest group's non-causal faces are listed
  options.max_reported = 1000;
  options.domain_volume = Rational(39 * 39);
  return options;
}

std::string full_report(const Certificate& c) {
  std::ostringstream out;
  write_summary(c, out);
  write_json_report(c, out);
  write_order(c, out);
  return out.str();
}

TEST(Scale, InteriorFacesComeInKeyOrderWithTheirKeys) {
  const SpaceTimeMeshData mesh = lattice_tents(12, 5);
  Certificate out;
  const detail::FaceTable table = detail::build_face_table(
      mesh.simplices, 2, static_cast<long>(mesh.vertex_count()), CertifyOptions{}, out);
  ASSERT_GT(table.interior.size(), 100u);
  EXPECT_EQ(2 * static_cast<long>(table.interior.size()) + table.boundary,
            4 * static_cast<long>(mesh.simplex_count()));
  for (std::size_t f = 0; f < table.interior.size(); ++f) {
    const detail::FaceKey key = table.key(f);
    // Both simplices hold the key's vertices and not the one opposite the face.
    for (int k = 0; k < 2; ++k) {
      const int* ids = mesh.simplices.data() + 4 * table.interior[f].simplex[k];
      for (int i = 0; i < 3; ++i) EXPECT_NE(std::find(ids, ids + 4, key[i]), ids + 4);
      EXPECT_EQ(std::find(key.begin(), key.begin() + 3, ids[table.interior[f].local[k]]),
                key.begin() + 3);
    }
    EXPECT_LT(table.interior[f].simplex[0], table.interior[f].simplex[1]);
    if (f > 0) {
      EXPECT_LT(table.key(f - 1), key) << "face " << f;
    }
  }
}

// Conformity reads the sides of the opposite vertices off decision 1's orientations
// (causality.cpp): the same signs as orientation tests on the points, with simplices listed
// in both orientations and folded ones (an apex moved below its base).
TEST(Scale, ConformitySidesFromOrientationsMatchTheOrientationTests) {
  SpaceTimeMeshData mesh = broken_lattice();
  for (std::size_t s = 0; s < mesh.simplex_count(); s += 3)
    std::swap(mesh.simplices[4 * s], mesh.simplices[4 * s + 2]);
  mesh.coordinates.at(2500 * 3 + 2) = Rational(-1, 8);
  const std::vector<ExactCone> cones = {ExactCone::from_wave_speed(Rational(1))};
  const detail::Work<double> work = detail::prepare_doubles(mesh, cones);
  Certificate out;
  const CertifyOptions options;
  std::vector<signed char> orientation;
  detail::decide_volumes<2>(work, options, out, orientation);
  const detail::FaceTable table =
      detail::build_face_table(work.simplices(), 2, work.vertex_count(), options, out);
  const detail::FaceDecisions decided = detail::decide_faces<2>(work, table, orientation);
  ASSERT_EQ(decided.face.size(), table.interior.size());
  long nonconforming = 0, below = 0;
  for (std::size_t f = 0; f < table.interior.size(); ++f) {
    const detail::FaceKey key = table.key(f);
    std::array<int, 4> ids = {key[0], key[1], key[2], 0};
    std::array<int, 2> side{};
    for (int k = 0; k < 2; ++k) {
      ids[3] = work.simplices()[4 * table.interior[f].simplex[k] + table.interior[f].local[k]];
      side[k] = detail::orientation_by_ids<3>(work, ids);
    }
    const detail::FaceDecision& d = decided.face[f];
    EXPECT_EQ(d.conforming, side[0] * side[1] < 0) << "face " << f;
    nonconforming += d.conforming ? 0 : 1;
    below += d.below >= 0 ? 1 : 0;
  }
  EXPECT_GT(nonconforming, 0);
  EXPECT_GT(below, 1000);
}

TEST(Scale, UniformPerVertexSlopesFailAtVertexZeroWithItsLine) {
  SpaceTimeMeshData mesh = lattice_tents(6, 2);
  mesh.slopes = std::vector<Rational>(mesh.vertex_count(), Rational(-1));
  try {
    (void)certify(mesh, CertifyOptions{});
    FAIL() << "a negative slope was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the cone at vertex 0 has slope -1"), std::string::npos)
        << e.what();
    EXPECT_EQ(e.line(), mesh.vertex_lines[0]);
  }
}

TEST(Scale, UniformPerVertexSlopesDecideAsTheOption) {
  SpaceTimeMeshData mesh = broken_lattice();
  CertifyOptions options = broken_options();
  const std::string with_option = full_report(certify(mesh, options));
  options.cones.clear();
  mesh.slopes = std::vector<Rational>(mesh.vertex_count(), Rational(1));
  EXPECT_EQ(full_report(certify(mesh, options)), with_option);
}

// The certificate with oneTBB allowed `threads` threads (one thread when built without it).
Certificate certify_on_threads(int threads, const SpaceTimeMeshData& mesh,
                               const CertifyOptions& options) {
#ifdef TENTS_CERTIFY_TBB
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                  static_cast<std::size_t>(threads));
#else
  (void)threads;
#endif
  return certify(mesh, options);
}

TEST(Scale, SameReportOnOneAndTwoThreads) {
  const SpaceTimeMeshData mesh = broken_lattice();
  const CertifyOptions options = broken_options();
  const std::string one = full_report(certify_on_threads(1, mesh, options));
  const Certificate c = certify_on_threads(2, mesh, options);
  const std::string two = full_report(c);
  // The mutations are all found, so the comparison covers every kind of message.
  EXPECT_FALSE(c.certified);
  EXPECT_GT(c.noncausal_faces, 0);
  EXPECT_FALSE(of_kind(c, "non-causal").empty());
  EXPECT_FALSE(of_kind(c, "winding").empty());
  EXPECT_FALSE(of_kind(c, "non-conforming").empty());
  EXPECT_FALSE(of_kind(c, "open-boundary").empty());
  EXPECT_GT(c.filter_decisions, 10000u);
  EXPECT_EQ(one, two);
}

// Points repeated under fresh ids with welding off: every face through a copy is two
// boundary faces, cracks in axis planes and in slanted ones (the lattice's diagonals), more
// than are reported. The sweeps run in parallel blocks; the report is the serial one.
TEST(Scale, SameCracksOnOneAndTwoThreads) {
  SpaceTimeMeshData mesh = lattice_tents(30, 4);
  const std::size_t points = mesh.vertex_count();
  for (std::size_t s = 0; s < mesh.simplex_count(); s += 7) {
    const int v = mesh.simplices[4 * s + 2];
    mesh.coordinates.insert(mesh.coordinates.end(), mesh.coordinates.begin() + 3 * v,
                            mesh.coordinates.begin() + 3 * v + 3);
    mesh.vertex_lines.push_back(0);
    mesh.simplices[4 * s + 2] = static_cast<int>(mesh.vertex_lines.size()) - 1;
  }
  ASSERT_GT(mesh.vertex_count(), points + 100);
  CertifyOptions options = wave_speed_one();
  options.weld = false;
  options.max_reported = 5;
  const std::string one = full_report(certify_on_threads(1, mesh, options));
  const Certificate c = certify_on_threads(2, mesh, options);
  const std::string two = full_report(c);
  EXPECT_GT(c.cracked_faces, 100);
  EXPECT_EQ(of_kind(c, "crack").size(), 5u);
  EXPECT_EQ(one, two);
}

}  // namespace
}  // namespace tents::verify
