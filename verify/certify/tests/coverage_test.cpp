// Coverage, cracks and winding (docs/certificate.md): each class of hostile mesh that a
// volume-only check used to certify, with the verdict it must get now.

#include <gtest/gtest.h>

#include "tents/number/error.hpp"
#include "test_meshes.hpp"

namespace tents::verify::testing {
namespace {

// The 1D domain [0, 2] with vertices 0, 1, 2 (the space mesh of capped_slab).
SpaceMeshData interval_domain() {
  SpaceMeshData d;
  d.file = "domain.sm";
  d.dimension = 1;
  d.coordinates = {q("0"), q("1"), q("2")};
  d.vertex_lines = {4, 5, 6};
  d.simplices = {0, 1, 1, 2};
  d.simplex_lines = {8, 9};
  return d;
}

CertifyOptions with_domain() {
  CertifyOptions o = wave_speed_one();
  o.domain = interval_domain();
  o.t0 = Rational(0);
  o.t1 = Rational(1);
  return o;
}

CertifyOptions with_volume(const std::string& v) {
  CertifyOptions o = wave_speed_one();
  o.domain_volume = q(v);
  return o;
}

void add_point(SpaceTimeMeshData& m, const std::vector<Rational>& p) {
  m.coordinates.insert(m.coordinates.end(), p.begin(), p.end());
  m.vertex_lines.push_back(static_cast<long>(m.vertex_lines.size()) + 5);
}
void add_simplex(SpaceTimeMeshData& m, const std::vector<int>& ids) {
  m.simplices.insert(m.simplices.end(), ids.begin(), ids.end());
  m.simplex_lines.push_back(static_cast<long>(m.simplex_lines.size()) + 50);
}
void remove_simplex(SpaceTimeMeshData& m, int s) {
  const int w = m.space_dimension + 2;
  m.simplices.erase(m.simplices.begin() + s * w, m.simplices.begin() + (s + 1) * w);
  m.simplex_lines.pop_back();
}

TEST(Coverage, CappedSlabIsCoveredOnceAgainstItsDomain) {
  const Certificate c = certify(capped_slab(), with_domain());
  EXPECT_TRUE(c.certified);
  EXPECT_EQ(c.coverage, "domain");
  ASSERT_TRUE(c.coverage_ok.has_value());
  EXPECT_TRUE(*c.coverage_ok);
  EXPECT_EQ(c.bottom_faces, 2);
  EXPECT_EQ(c.top_faces, 2);
  EXPECT_EQ(c.lateral_faces, 2);
  EXPECT_EQ(c.open_boundary_faces, 0);
  EXPECT_EQ(c.domain_components, 1);
}

TEST(Coverage, CappedSlabWithTheDomainVolumeOnly) {
  const Certificate c = certify(capped_slab(), with_volume("2"));
  EXPECT_TRUE(c.certified);
  EXPECT_EQ(c.coverage, "domain-volume");
}

// A simplex removed and an equal one duplicated on fresh vertex ids: volume 2 still.
TEST(Coverage, HolePlusOverlapOfEqualVolume) {
  SpaceTimeMeshData m = capped_slab();
  remove_simplex(m, 3);  // (2 5 3) goes: a hole
  add_point(m, {q("0"), q("0")});
  add_point(m, {q("1"), q("0")});
  add_point(m, {q("1"), q("1")});
  add_simplex(m, {6, 7, 8});  // a copy of simplex 0 on fresh ids
  for (const bool weld : {true, false}) {
    for (const CertifyOptions& base : {with_domain(), with_volume("2")}) {
      CertifyOptions o = base;
      o.weld = weld;
      const Certificate c = certify(m, o);
      EXPECT_FALSE(c.certified) << "weld " << weld << " " << c.coverage;
      EXPECT_GT(c.nonconforming_faces, 0) << "weld " << weld;
    }
  }
}

TEST(Coverage, OverlappingSimplexWithoutASharedFace) {
  SpaceTimeMeshData m = capped_slab();
  add_point(m, {q("1/2"), q("1/5")});
  add_point(m, {q("3/2"), q("1/5")});
  add_point(m, {q("1"), q("4/5")});
  add_simplex(m, {6, 7, 8});
  for (const CertifyOptions& o : {with_domain(), with_volume("2")}) {
    const Certificate c = certify(m, o);
    EXPECT_FALSE(c.certified);
    EXPECT_GT(c.open_boundary_faces + c.outside_domain, 0);
  }
}

TEST(Coverage, StraySimplexOutsideTheDomain) {
  SpaceTimeMeshData m = capped_slab();
  add_point(m, {q("5"), q("0")});
  add_point(m, {q("6"), q("0")});
  add_point(m, {q("5"), q("1")});
  add_simplex(m, {6, 7, 8});
  const Certificate c = certify(m, with_domain());
  EXPECT_FALSE(c.certified);
  EXPECT_EQ(c.open_boundary_faces, 3);  // its three sides are on no boundary of the region
  EXPECT_FALSE(certify(m, with_volume("5/2")).certified);
}

// A parallelogram of area 2 over [0, 2] x [0, 1], sheared: bottom [0, 2], top [1, 3].
TEST(Coverage, ShearedSlab) {
  const SpaceTimeMeshData m =
      make_mesh(1, {{q("0"), q("0")}, {q("2"), q("0")}, {q("3"), q("1")}, {q("1"), q("1")}},
                {{0, 1, 2}, {0, 2, 3}});
  const Certificate by_volume = certify(m, with_volume("2"));
  EXPECT_FALSE(by_volume.certified);
  EXPECT_EQ(by_volume.open_boundary_faces, 2);  // the slanted sides are not vertical
  EXPECT_FALSE(certify(m, with_domain()).certified);
}

// A pentagon around c = (0, 0) with rational vertices (roughly on a circle).
const std::vector<std::vector<Rational>>& pentagon() {
  static const std::vector<std::vector<Rational>> ring = {{q("1"), q("0")},
                                                          {q("3/10"), q("19/20")},
                                                          {q("-4/5"), q("3/5")},
                                                          {q("-4/5"), q("-3/5")},
                                                          {q("3/10"), q("-19/20")}};
  return ring;
}

// Five triangles (c, P_i, P_(i + step)) around c: step 1 winds once; step 2 visits the
// pentagon as a pentagram, every shared edge has its two triangles on opposite sides, yet
// they wind twice around c.
SpaceTimeMeshData pentagon_fan(int step) {
  std::vector<std::vector<Rational>> points = {{q("0"), q("0")}};
  points.insert(points.end(), pentagon().begin(), pentagon().end());
  std::vector<std::vector<int>> triangles;
  for (int i = 0; i < 5; ++i)
    triangles.push_back({0, 1 + (step * i) % 5, 1 + (step * i + step) % 5});
  return make_mesh(1, points, triangles);
}

TEST(Coverage, FanWindingTwiceAroundAVertex) {
  const Certificate c = certify(pentagon_fan(2), wave_speed_one());
  EXPECT_EQ(c.nonconforming_faces, 0);  // each shared edge looks fine on its own
  EXPECT_EQ(c.winding_faces, 1);
  ASSERT_FALSE(of_kind(c, "winding").empty());
  EXPECT_EQ(of_kind(c, "winding")[0].vertices, std::vector<long>{0});
  EXPECT_FALSE(c.certified);
}

TEST(Coverage, FanWindingOnceIsFine) {
  const SpaceTimeMeshData m = pentagon_fan(1);
  const Certificate c = certify(m, wave_speed_one());
  EXPECT_EQ(c.winding_faces, 0);
  EXPECT_EQ(c.nonconforming_faces, 0);
}

// The same pentagram around a vertical edge in 2D x TIME: tetrahedra (c0, c1, P_a, P_b).
TEST(Coverage, TetrahedraWindingTwiceAroundAnEdge) {
  std::vector<std::vector<Rational>> points = {{q("0"), q("0"), q("0")}, {q("0"), q("0"), q("1")}};
  for (const auto& p : pentagon()) points.push_back({p[0], p[1], q("1/2")});
  std::vector<std::vector<int>> twice, once;
  for (int i = 0; i < 5; ++i) {
    twice.push_back({0, 1, 2 + (2 * i) % 5, 2 + (2 * i + 2) % 5});
    once.push_back({0, 1, 2 + i, 2 + (i + 1) % 5});
  }
  const Certificate c = certify(make_mesh(2, points, twice), wave_speed_one());
  EXPECT_EQ(c.winding_faces, 1);
  EXPECT_FALSE(c.certified);
  EXPECT_EQ(certify(make_mesh(2, points, once), wave_speed_one()).winding_faces, 0);
}

TEST(Coverage, EmptyMeshIsNeverCertified) {
  const SpaceTimeMeshData empty = make_mesh(1, {{q("0"), q("0")}}, {});
  EXPECT_FALSE(certify(empty, with_volume("1")).certified);
  EXPECT_FALSE(certify(empty, wave_speed_one()).certified);
  EXPECT_FALSE(of_kind(certify(empty, wave_speed_one()), "empty").empty());
}

// The same point under two ids: the pole 1-3 of simplices 0 and 1 becomes two boundary faces.
SpaceTimeMeshData cracked_slab() {
  SpaceTimeMeshData m = capped_slab();
  add_point(m, {q("1"), q("1")});  // vertex 6 = vertex 3
  // simplex 1 (1 2 3) and 3 (2 5 3) use the copy
  m.simplices[1 * 3 + 2] = 6;
  m.simplices[3 * 3 + 2] = 6;
  return m;
}

TEST(Cracks, RepeatedPointIsOnePointWhenWelded) {
  CertifyOptions o = with_domain();
  o.weld = true;
  const Certificate c = certify(cracked_slab(), o);
  EXPECT_TRUE(c.certified);
  EXPECT_EQ(c.welded_points, 1);
}

TEST(Cracks, RepeatedPointWithWeldingOffIsACrack) {
  for (const CertifyOptions& base : {wave_speed_one(), with_domain(), with_volume("2")}) {
    CertifyOptions o = base;
    o.weld = false;
    o.max_group = 1;  // the hidden pole would make k look like 1
    const Certificate c = certify(cracked_slab(), o);
    EXPECT_FALSE(c.certified);
    EXPECT_EQ(c.cracked_faces, 1);
    EXPECT_GT(c.nonconforming_faces, 0);  // the summary no longer says 0 non-conforming
    ASSERT_FALSE(of_kind(c, "crack").empty());
  }
}

// A hanging node E on the diagonal A-C of the rectangle [0, 2] x [0, 1]: one triangle on one
// side, two on the other; the diagonal is never an interior face.
TEST(Cracks, HangingNode) {
  const SpaceTimeMeshData m = make_mesh(
      1,
      {{q("0"), q("0")}, {q("2"), q("0")}, {q("2"), q("1")}, {q("0"), q("1")}, {q("1"), q("1/2")}},
      {{0, 1, 2}, {0, 4, 3}, {4, 2, 3}});
  for (const CertifyOptions& o : {wave_speed_one(), with_volume("2")}) {
    const Certificate c = certify(m, o);
    EXPECT_FALSE(c.certified);
    EXPECT_EQ(c.cracked_faces, 2);  // A-C overlaps A-E and E-C
  }
}

// Two slabs pitched one after the other and concatenated (fresh ids for the second): the
// shared front is one set of points, so the schedule has the levels of both slabs; apart, the
// front would be two boundary faces per element and the second slab would not wait for the
// first.
// Hanging nodes on a slanted face (x + t = 2) and on a vertical one (x = 0) of one triangle:
// the flat planes x_k = c are grouped without rational arithmetic, the others with it, and
// both kinds are found, on the double and on the rational path (coordinates / 3).
TEST(Cracks, FlatAndSlantedCracksInOneMeshOnBothPaths) {
  for (const Rational& unit : {Rational(1), Rational(1, 3)}) {
    const auto p = [&](int x, int t) { return std::vector<Rational>{unit * x, unit * t}; };
    const SpaceTimeMeshData m =
        make_mesh(1, {p(0, 0), p(2, 0), p(0, 2), p(1, 1), p(2, 2), p(-1, 1), p(0, 1)},
                  {{0, 1, 2}, {1, 3, 4}, {3, 2, 4}, {0, 5, 6}, {6, 5, 2}});
    const Certificate c = certify(m, wave_speed_one());
    EXPECT_EQ(c.arithmetic, unit == 1 ? "filtered doubles" : "rationals");
    EXPECT_FALSE(c.certified);
    EXPECT_EQ(c.cracked_faces, 4);  // 0-2 overlaps 1-3 and 3-2, and 0-6 and 6-2 (x = 0)
    EXPECT_EQ(of_kind(c, "crack").size(), 4u);
    EXPECT_TRUE(names(of_kind(c, "crack"), 0, 1));
    EXPECT_TRUE(names(of_kind(c, "crack"), 0, 2));
    EXPECT_TRUE(names(of_kind(c, "crack"), 0, 3));
    EXPECT_TRUE(names(of_kind(c, "crack"), 0, 4));
  }
}

// More overlapping pairs than max_reported: all counted, max_reported listed.
TEST(Cracks, EveryOverlapCountedBeyondTheReportedOnes) {
  std::vector<std::vector<Rational>> points = {
      {q("0"), q("0")}, {q("8"), q("0")}, {q("0"), q("-1")}};
  std::vector<std::vector<int>> simplices = {{0, 1, 2}};  // bottom face 0-1 from below
  for (int i = 0; i < 8; ++i) {                           // eight triangles above [i, i + 1]
    points.push_back({Rational(i), q("0")});
    points.push_back({Rational(i + 1), q("0")});
    points.push_back({Rational(i), q("1")});
    simplices.push_back({3 + 3 * i, 4 + 3 * i, 5 + 3 * i});
  }
  CertifyOptions o = wave_speed_one();
  o.weld = false;
  o.max_reported = 3;
  const Certificate c = certify(make_mesh(1, points, simplices), o);
  EXPECT_EQ(c.cracked_faces, 8);
  EXPECT_EQ(of_kind(c, "crack").size(), 3u);
}

TEST(Cracks, ConcatenatedSlabsAreOneScheduleWhenWelded) {
  const SpaceTimeMeshData first = capped_slab();
  SpaceTimeMeshData both = first;
  const int offset = static_cast<int>(first.vertex_count());
  for (std::size_t v = 0; v < first.vertex_count(); ++v) {
    add_point(both, {first.coordinates[2 * v], first.coordinates[2 * v + 1] + 1});
  }
  for (std::size_t i = 0; i < first.simplices.size(); i += 3) {
    add_simplex(both, {first.simplices[i] + offset, first.simplices[i + 1] + offset,
                       first.simplices[i + 2] + offset});
  }
  CertifyOptions o = with_domain();
  o.t1 = Rational(2);
  const long one = certify(first, with_domain()).levels;
  const Certificate welded = certify(both, o);
  EXPECT_TRUE(welded.certified);
  EXPECT_EQ(welded.levels, 2 * one);
  EXPECT_EQ(welded.welded_points, 3);
  o.weld = false;
  const Certificate apart = certify(both, o);
  EXPECT_FALSE(apart.certified);
  EXPECT_EQ(apart.cracked_faces, 2);  // the two elements of the shared front
}

TEST(Domain, DecimalsThatAreNotDoublesGetAHint) {
  // tents pitch rounds the domain's 1/10 to double(0.1): compared exactly, the slab's corner
  // is over no domain vertex; with --numbers double the domain is rounded the same way.
  const Rational d = to_rational(0.1);
  const SpaceTimeMeshData m = make_mesh(
      1, {{q("0"), q("0")}, {d, q("0")}, {d, q("1")}, {q("0"), q("1")}}, {{0, 1, 2}, {0, 2, 3}});
  CertifyOptions o = with_domain();
  o.domain->coordinates = {q("0"), q("1/10")};
  o.domain->vertex_lines = {4, 5};
  o.domain->simplices = {0, 1};
  o.domain->simplex_lines = {7};
  const Certificate exact = certify(m, o);
  EXPECT_FALSE(exact.certified);
  EXPECT_FALSE(of_kind(exact, "domain-rounding").empty());
  o.numbers_as_doubles = true;
  const Certificate rounded = certify(m, o);
  EXPECT_TRUE(rounded.coverage_ok.value_or(false));
  EXPECT_TRUE(rounded.certified);
}

TEST(Domain, NonEmbeddedDomainIsRefused) {
  CertifyOptions o = with_domain();
  o.domain->coordinates.push_back(q("1/2"));
  o.domain->coordinates.push_back(q("3/2"));
  o.domain->vertex_lines.push_back(7);
  o.domain->vertex_lines.push_back(8);
  o.domain->simplices.push_back(3);
  o.domain->simplices.push_back(4);
  o.domain->simplex_lines.push_back(10);
  EXPECT_THROW(certify(capped_slab(), o), InputError);
}

TEST(Domain, TwoComponentsAreCheckedEachOnItsOwn) {
  // Domain [0, 2] and [5, 6]; the slab covers only the first: the second's volume is missing.
  CertifyOptions o = with_domain();
  o.domain->coordinates.push_back(q("5"));
  o.domain->coordinates.push_back(q("6"));
  o.domain->vertex_lines.push_back(7);
  o.domain->vertex_lines.push_back(8);
  o.domain->simplices.push_back(3);
  o.domain->simplices.push_back(4);
  o.domain->simplex_lines.push_back(10);
  const Certificate c = certify(capped_slab(), o);
  EXPECT_EQ(c.domain_components, 2);
  EXPECT_FALSE(c.certified);
  EXPECT_FALSE(of_kind(c, "volume-mismatch").empty());
}

TEST(Domain, NonFlatInitialFront) {
  // The front t0 = (0, 1/2, 0) at x = 0, 1, 2; top 1. One tent at each end fills the slab:
  // simplices over [0, 1]: (0, 1, 3) with 3 = (0, 1) and (1, 4, 3) with 4 = (1, 1).
  const SpaceTimeMeshData m = make_mesh(1,
                                        {{q("0"), q("0")},
                                         {q("1"), q("1/2")},
                                         {q("2"), q("0")},
                                         {q("0"), q("1")},
                                         {q("1"), q("1")},
                                         {q("2"), q("1")}},
                                        {{0, 1, 3}, {1, 4, 3}, {1, 2, 5}, {1, 5, 4}});
  CertifyOptions o = wave_speed_one();
  o.domain = interval_domain();
  o.domain->times = std::vector<Rational>{q("0"), q("1/2"), q("0")};
  o.t1 = Rational(1);
  const Certificate c = certify(m, o);
  EXPECT_TRUE(c.coverage_ok.value_or(false));
  EXPECT_EQ(c.bottom_faces, 2);
  // Without the front, the bottom faces are not on the flat bottom t = 0.
  CertifyOptions flat = with_domain();
  EXPECT_FALSE(certify(m, flat).coverage_ok.value_or(true));
}

}  // namespace
}  // namespace tents::verify::testing
