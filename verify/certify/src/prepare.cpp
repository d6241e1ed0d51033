// From the reader's exact numbers to the numbers the decisions run on, and the cone field.

#include <gmp.h>

#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "fixed_point.hpp"
#include "internal.hpp"
#include "tents/number/error.hpp"

namespace tents::verify::detail {
namespace {

// --lipschitz from resolve_cones to the Work that the next prepare_* builds (see
// internal.hpp: certify.cpp gives the options to resolve_cones only). Taken, not copied, so
// that a later run without the option cannot inherit it.
thread_local std::optional<Rational> pending_lipschitz;

// True when x is exactly a finite double (then *out is it). Same answer as
// tents::exactly_double, without temporaries: a dyadic p / 2^k whose odd part of p has at
// most 53 bits and whose bits lie within the double range (subnormals included). This runs
// once per number read, so on a million-simplex mesh it must be cheap.
bool fast_exact_double(const Rational& x, double* out) {
  if (x.is_zero()) {
    *out = 0.0;
    return true;
  }
  const mpq_srcptr q = x.backend().data();
  const mpz_srcptr num = mpq_numref(q);
  const mpz_srcptr den = mpq_denref(q);
  const long den_bits = static_cast<long>(mpz_sizeinbase(den, 2));
  if (static_cast<long>(mpz_scan1(den, 0)) != den_bits - 1) return false;  // not 2^k
  const long k = den_bits - 1;
  // The lowest set bit of a negative number in two's complement is that of its magnitude.
  const long low = static_cast<long>(mpz_scan1(num, 0)) - k;
  const long high = static_cast<long>(mpz_sizeinbase(num, 2)) - 1 - k;
  if (high - low >= 53 || low < -1074 || high > 1023) return false;
  *out = mpq_get_d(q);  // truncation, exact here
  return true;
}

double to_double(const Rational& x) {
  double d = 0.0;
  return fast_exact_double(x, &d) ? d : nearest_double(x);
}

bool cone_is_double(const ExactCone& c) {
  double d = 0.0;
  if (!fast_exact_double(c.speed, &d) || !fast_exact_double(c.slope, &d)) return false;
  for (const Rational& m : c.metric) {
    if (!fast_exact_double(m, &d)) return false;
  }
  return true;
}

Cone cone_to_double(const ExactCone& c) {
  Cone out;
  out.speed = to_double(c.speed);
  out.slope = to_double(c.slope);
  out.isotropic = c.isotropic;
  for (std::size_t i = 0; i < c.metric.size(); ++i) out.metric[i] = to_double(c.metric[i]);
  return out;
}

// Sylvester's criterion, exactly: M (n x n, packed) is positive definite iff its leading
// principal minors are all > 0. Returns the order (1..n) of the first minor that is not, with
// its value, or 0 when M is positive definite. A metric that is not would admit gradients of
// any length along some direction (or every gradient, for M = 0): every face would pass.
int first_bad_minor(const ExactCone& c, int n, Rational* value) {
  const auto m = [&](int i, int j) -> const Rational& { return c.metric[packed_index(i, j)]; };
  Rational minor = m(0, 0);
  if (minor.sign() <= 0) {
    *value = minor;
    return 1;
  }
  if (n < 2) return 0;
  minor = m(0, 0) * m(1, 1) - m(0, 1) * m(0, 1);
  if (minor.sign() <= 0) {
    *value = minor;
    return 2;
  }
  if (n < 3) return 0;
  minor = m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(1, 2)) -
          m(0, 1) * (m(0, 1) * m(2, 2) - m(1, 2) * m(0, 2)) +
          m(0, 2) * (m(0, 1) * m(1, 2) - m(1, 1) * m(0, 2));
  if (minor.sign() <= 0) {
    *value = minor;
    return 3;
  }
  return 0;
}

// The file's per-vertex slopes and metrics, in either form of the mesh (mesh_data.hpp).
class FileCones {
 public:
  explicit FileCones(const SpaceTimeMeshData& mesh) : mesh_(mesh) {}
  std::size_t slope_count() const {
    return mesh_.compact ? mesh_.compact_slopes->size() : mesh_.slopes->size();
  }
  std::size_t metric_count() const {
    return mesh_.compact ? mesh_.compact_metrics->size() : mesh_.metrics->size();
  }
  bool same_slope(std::size_t a, std::size_t b) const {
    return mesh_.compact ? mesh_.compact_slopes->equal(a, b)
                         : (*mesh_.slopes)[a] == (*mesh_.slopes)[b];
  }
  bool same_metric(std::size_t a, std::size_t b) const {
    return mesh_.compact ? mesh_.compact_metrics->equal(a, b)
                         : (*mesh_.metrics)[a] == (*mesh_.metrics)[b];
  }
  Rational slope(std::size_t v) const {
    return mesh_.compact ? mesh_.compact_slopes->exact(v) : (*mesh_.slopes)[v];
  }
  Rational metric(std::size_t i) const {
    return mesh_.compact ? mesh_.compact_metrics->exact(i) : (*mesh_.metrics)[i];
  }

 private:
  const SpaceTimeMeshData& mesh_;
};

std::string metric_text(const ExactCone& c, int n) {
  std::string out;
  for (int k = 0; k < n * (n + 1) / 2; ++k) out += (k ? " " : "") + exact_text(c.metric[k]);
  return out;
}

}  // namespace

std::vector<ExactCone> resolve_cones(const SpaceTimeMeshData& mesh, const CertifyOptions& options) {
  const std::size_t vertices = mesh.vertex_count();
  const int n = mesh.space_dimension;
  std::vector<ExactCone> cones;
  bool uniform_from_file = false;  // one cone standing for every vertex's equal one
  if (!options.cones.empty()) {
    if (options.cones.size() != 1 && options.cones.size() != vertices) {
      throw InputError(mesh.file, 0,
                       "the cone field has " + std::to_string(options.cones.size()) +
                           " entries for " + std::to_string(vertices) + " vertices");
    }
    cones = options.cones;
  } else if (mesh.has_slopes()) {
    const std::size_t packed = static_cast<std::size_t>(n * (n + 1) / 2);
    const FileCones file(mesh);
    if (file.slope_count() != vertices ||
        (mesh.has_metrics() && file.metric_count() != packed * vertices)) {
      throw InputError(mesh.file, 0, "the per-vertex slopes or metrics do not match the vertices");
    }
    // The same cone at every vertex (a constant slope written per vertex) is kept once:
    // 8 exact numbers per vertex would cost more than the whole face table. The decisions
    // read work.cone(v), the same cone either way.
    bool uniform = vertices > 0;
    for (std::size_t v = 1; v < vertices && uniform; ++v) {
      uniform = file.same_slope(v, 0);
      for (std::size_t i = 0; i < packed && uniform && mesh.has_metrics(); ++i)
        uniform = file.same_metric(v * packed + i, i);
    }
    uniform_from_file = uniform && vertices > 1;
    cones.resize(uniform ? 1 : vertices);
    for (std::size_t v = 0; v < cones.size(); ++v) {
      cones[v].slope = file.slope(v);
      if (mesh.has_metrics()) {
        cones[v].isotropic = false;
        for (std::size_t i = 0; i < packed; ++i) cones[v].metric[i] = file.metric(v * packed + i);
      }
    }
  } else {
    throw InputError(mesh.file, 0,
                     "no cone: give --wave-speed, --slope or --slope-file, or a file with "
                     "per-vertex slopes");
  }
  for (std::size_t v = 0; v < cones.size(); ++v) {
    // A uniform cone that fails fails first at vertex 0, as the per-vertex check would.
    const bool per_vertex = (cones.size() == vertices && vertices > 1) || uniform_from_file;
    const long line = per_vertex ? mesh.vertex_line(v) : 0;
    if (cones[v].slope.sign() <= 0 || cones[v].speed.sign() <= 0) {
      throw InputError(mesh.file, line,
                       "the cone at vertex " + std::to_string(v) + " has slope " +
                           exact_text(cones[v].slope) + " and speed " + exact_text(cones[v].speed) +
                           ": both must be > 0");
    }
    Rational minor;
    const int bad = cones[v].isotropic ? 0 : first_bad_minor(cones[v], n, &minor);
    if (bad > 0) {
      // The metrics section has no line numbers of its own: the vertex's line names it.
      throw InputError(mesh.file, line,
                       "the metric at vertex " + std::to_string(v) + " (" +
                           metric_text(cones[v], n) + ") is not positive definite: its leading " +
                           "principal minor of order " + std::to_string(bad) + " is " +
                           exact_text(minor) + " (must be > 0)");
    }
  }
  if (options.lipschitz && options.lipschitz->sign() < 0) {
    throw InputError(
        "--lipschitz", 0,
        exact_text(*options.lipschitz) + " is not a Lipschitz constant (must be >= 0)");
  }
  pending_lipschitz = options.lipschitz;
  return cones;
}

bool all_exact_doubles(const SpaceTimeMeshData& mesh, const std::vector<ExactCone>& cones) {
  double d = 0.0;
  if (mesh.compact && !mesh.compact_coordinates.all_doubles()) return false;
  for (const Rational& x : mesh.coordinates) {
    if (!fast_exact_double(x, &d)) return false;
  }
  for (const ExactCone& c : cones) {
    if (!cone_is_double(c)) return false;
  }
  return true;
}

Work<double> prepare_doubles(const SpaceTimeMeshData& mesh, const std::vector<ExactCone>& cones,
                             std::vector<double>* take) {
  Work<double> work;
  work.n = mesh.space_dimension;
  work.source = &mesh;
  work.lipschitz = std::exchange(pending_lipschitz, std::nullopt);
  work.input_simplices = &mesh.simplices;
  if (mesh.compact) {
    // Exact doubles already; --numbers double rounds the side table's exceptions.
    if (take != nullptr) {
      work.coordinates = std::move(*take);
    } else {
      work.coordinates = mesh.compact_coordinates.values;
    }
    for (const auto& [i, x] : mesh.compact_coordinates.exceptions)
      work.coordinates[i] = nearest_double(x);
  } else {
    work.coordinates.reserve(mesh.coordinates.size());
    for (const Rational& x : mesh.coordinates) work.coordinates.push_back(to_double(x));
  }
  work.cones.reserve(cones.size());
  for (const ExactCone& c : cones) work.cones.push_back(cone_to_double(c));
  // Only --numbers double can round a number out of range; no predicate can take infinity.
  for (const double x : work.coordinates) {
    if (!std::isfinite(x))
      throw InputError(mesh.file, 0, "a coordinate is beyond the double range");
  }
  work.fixed_exponent = fixed_point_exponent(work.coordinates);
  if (auto fixed = small_fixed_point(work.coordinates, work.fixed_exponent))
    work.fixed = std::move(*fixed);
  return work;
}

Work<Rational> prepare_exact(const SpaceTimeMeshData& mesh, const std::vector<ExactCone>& cones) {
  Work<Rational> work;
  work.n = mesh.space_dimension;
  work.source = &mesh;
  work.lipschitz = std::exchange(pending_lipschitz, std::nullopt);
  work.input_simplices = &mesh.simplices;
  if (mesh.compact) {
    work.coordinates.reserve(mesh.coordinate_count());
    for (std::size_t i = 0; i < mesh.coordinate_count(); ++i)
      work.coordinates.push_back(mesh.coordinate(i));
  } else {
    work.coordinates = mesh.coordinates;
  }
  work.cones = cones;
  return work;
}

}  // namespace tents::verify::detail
