// Watchdog tests (issue 17, item 2): pitching at coordinates where the double gradients and
// apex guesses overflow (2D above about 1e154, 3D above about 1e102) and from starts far
// from the origin. Each case must end quickly (CTest TIMEOUT on this executable) with a
// completed, exactly valid slab, a clean stuck result naming legal bases, or an InputError;
// no hang, no abort, no other exception. The meshes are small on purpose: at these scales
// the exact stages decide most faces (the filters are another part of the issue).

#include <gtest/gtest.h>

#include <cmath>
#include <exception>
#include <ostream>
#include <string>
#include <typeinfo>
#include <vector>

#include "tents/field/cone_field.hpp"
#include "tents/number/error.hpp"
#include "tents/number/rational.hpp"
#include "tents/pitch/pitch_slab.hpp"
#include "tents/support/bounded_pulse_field.hpp"
#include "test_meshes.hpp"

namespace tents {
namespace {

using testing::CollectingSink;

// More tents than any of these slabs needs: a front that stops advancing fails the test
// instead of running into the timeout.
constexpr long kTentBudget = 5000;
struct TooManyTents {};

struct BudgetSink final : CollectingSink {
  void add_tent(const TentView& tent) override {
    if (static_cast<long>(tents.size()) >= kTentBudget) throw TooManyTents{};
    CollectingSink::add_tent(tent);
  }
};

enum class Outcome { completed, stuck, input_error, failed };

const char* name(Outcome o) {
  switch (o) {
    case Outcome::completed:
      return "completed";
    case Outcome::stuck:
      return "stuck";
    case Outcome::input_error:
      return "input error";
    case Outcome::failed:
      return "failed";
  }
  return "?";
}

std::ostream& operator<<(std::ostream& out, Outcome o) {
  return out << name(o);
}

// Exact checks of a pitched slab (CollectingSink::first_invalid_simplex).
template <int Dim>
void expect_exactly_valid(const CollectingSink& sink) {
  ASSERT_EQ(sink.first_invalid_simplex<Dim>(), -1);
}

// Coordinates times `scale` (rounded; the meshes are far from non-acute).
SpaceMeshData scaled_mesh(const SpaceMeshData& data, double scale) {
  std::vector<double> x;
  for (const Rational& c : data.coordinates) x.push_back(nearest_double(c) * scale);
  return testing::mesh_data(data.dimension, x, data.simplices);
}

SpaceMeshData triangle() {
  return testing::mesh_data(2, {0, 0, 1, 0, 0.5, 0.8660254037844386}, {0, 1, 2});
}
SpaceMeshData tetrahedron() {
  return testing::mesh_data(3, {1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1}, {0, 1, 2, 3});
}

template <int Dim>
Outcome run(const SpaceMeshData& data, const ConeField& field, double start, double until) {
  const std::string where = "start " + std::to_string(start) + " until " + std::to_string(until);
  try {
    const SpaceMesh mesh = SpaceMesh::build(data, {});
    BudgetSink sink;
    sink.dimension = Dim;
    PitchOptions options;
    options.end_time = until;
    const SlabResult r = pitch_slab(mesh, field, {}, start, options, sink);
    if (r.completed) {
      expect_exactly_valid<Dim>(sink);
      return Outcome::completed;
    }
    // Stuck: honest only if it names bases that are legal and below T.
    EXPECT_FALSE(r.stuck_bases.empty()) << where;
    for (const int v : r.stuck_bases) EXPECT_TRUE(mesh.active(v)) << where;
    expect_exactly_valid<Dim>(sink);
    return Outcome::stuck;
  } catch (const InputError&) {
    return Outcome::input_error;
  } catch (const TooManyTents&) {
    ADD_FAILURE() << where << ": more than " << kTentBudget << " tents";
  } catch (const std::exception& e) {
    ADD_FAILURE() << where << ": " << typeid(e).name() << ": " << e.what();
  }
  return Outcome::failed;
}

// until = start + layers * scale when that is a double above start, else the next double.
double slab_end(double start, double scale, double layers) {
  const double end = start + layers * scale;
  return std::isfinite(end) && end > start ? end : std::nextafter(start, HUGE_VAL);
}

TEST(Watchdog, TriangleAt1e200) {
  // The case: it never returned from --start -2 and aborted from --start 3.
  const auto field = constant_slope_field(1.0);
  for (const double start : {-2.0, 3.0, 0.0}) {
    EXPECT_EQ(run<2>(scaled_mesh(triangle(), 1e200), *field, start, 1e201), Outcome::completed)
        << start;
  }
}

TEST(Watchdog, TetrahedronAndIcosahedralStarAt1e110) {
  const auto field = constant_slope_field(1.0);
  for (const double start : {-2.0, 3.0, 1e110}) {
    EXPECT_EQ(run<3>(scaled_mesh(tetrahedron(), 1e110), *field, start, start + 4e110),
              Outcome::completed);
    EXPECT_EQ(run<3>(scaled_mesh(testing::icosahedral_star(), 1e110), *field, start, start + 3e110),
              Outcome::completed);
  }
}

TEST(Watchdog, LatticeAt2To1000FromNear2e77) {
  const auto field = constant_slope_field(1.0);
  const double h = std::ldexp(1.0, 1000);
  for (const double start : {2e77, std::nextafter(2e77, 0.0), -2e77}) {
    EXPECT_EQ(run<2>(testing::equilateral_patch(2, 2, h), *field, start, 3 * h), Outcome::completed)
        << start;
  }
}

TEST(Watchdog, TwoAndThreeDimensionsFrom1e110To1e300AnyStart) {
  const auto field = constant_slope_field(1.0);
  const double starts[] = {-1e300, -1e200, -1.0, 0.0, 7.0, 1e200, 1e300};
  for (const double scale : {1e110, 1e154, 1e200, 1e300}) {
    for (const double start : starts) {
      const double until = slab_end(start, scale, 2.5);
      const Outcome o2 = run<2>(scaled_mesh(triangle(), scale), *field, start, until);
      EXPECT_NE(o2, Outcome::failed) << "2D scale " << scale << " start " << start;
      // Where the doubles near the start are finer than a tent's height (about 0.8 scale at
      // slope 1), it must complete; elsewhere the one-ulp tent is too steep: stuck.
      const bool representable = std::nextafter(start, HUGE_VAL) - start < scale / 8;
      if (representable) {
        EXPECT_EQ(o2, Outcome::completed) << scale << " " << start;
      }
      const Outcome o3 = run<3>(scaled_mesh(tetrahedron(), scale), *field, start, until);
      EXPECT_NE(o3, Outcome::failed) << "3D scale " << scale << " start " << start;
      if (representable) {
        EXPECT_EQ(o3, Outcome::completed) << scale << " " << start;
      }
    }
  }
}

TEST(Watchdog, TimeDependentFieldAtExtremeScale) {
  // The own-cone search at 1e200: bounded, and every apex the exact predicate's.
  const support::BoundedPulseField field(1.0, 0.5, 1e-200);
  for (const double start : {0.0, 1e200, -1e300}) {
    const Outcome o =
        run<2>(scaled_mesh(triangle(), 1e200), field, start, slab_end(start, 1e200, 3));
    EXPECT_NE(o, Outcome::failed) << start;
  }
}

TEST(Watchdog, NonFiniteStartOrEndIsAnInputError) {
  const auto field = constant_slope_field(1.0);
  for (const double bad : {double(NAN), HUGE_VAL, -HUGE_VAL}) {
    EXPECT_EQ(run<2>(triangle(), *field, bad, 1.0), Outcome::input_error) << bad;
    EXPECT_EQ(run<2>(triangle(), *field, 0.0, bad), Outcome::input_error) << bad;
  }
}

}  // namespace
}  // namespace tents
