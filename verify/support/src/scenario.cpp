#include "tents/support/scenario.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "tents/mesh/dimension.hpp"
#include "tents/number/error.hpp"
#include "tents/number/format.hpp"
#include "tents/predicates/causal_face.hpp"
#include "tents/support/acute_meshes.hpp"

namespace tents::support {

double unit_random(std::uint32_t seed, std::uint64_t index) {
  std::uint64_t z = (static_cast<std::uint64_t>(seed) << 32) + index + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1p-53;
}

bool is_acute_mesh(const SpaceMeshData& data) {
  try {
    SpaceMesh::build(data, {true});
    return true;
  } catch (const InputError&) {
    return false;
  }
}

SpaceMeshData scaled(const SpaceMeshData& data, int exponent) {
  SpaceMeshData out = data;
  Integer power(1);
  power <<= static_cast<unsigned>(std::abs(exponent));
  for (Rational& x : out.coordinates) {
    if (exponent >= 0) {
      x *= Rational(power);
    } else {
      x /= Rational(power);
    }
  }
  return out;
}

namespace {

// Removes vertices that no simplex uses (holes, partial stars) and renumbers.
SpaceMeshData compact(int dimension, const std::vector<double>& x, const std::vector<int>& s) {
  const int nv = static_cast<int>(x.size()) / dimension;
  std::vector<int> renumber(nv, -1);
  std::vector<double> kept_x;
  int next = 0;
  for (int id : s) {
    if (renumber[id] < 0) renumber[id] = -2;
  }
  for (int v = 0; v < nv; ++v) {
    if (renumber[v] == -2) {
      renumber[v] = next++;
      for (int j = 0; j < dimension; ++j) kept_x.push_back(x[v * dimension + j]);
    }
  }
  std::vector<int> kept_s;
  for (int id : s) kept_s.push_back(renumber[id]);
  return mesh_data(dimension, kept_x, kept_s);
}

// Moves every coordinate by amplitude * (2u - 1); the caller halves the amplitude when the
// result is not acute.
std::vector<double> jitter(const std::vector<double>& x, double amplitude, std::uint32_t seed) {
  std::vector<double> out = x;
  if (amplitude == 0.0) return out;
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] += amplitude * (2.0 * unit_random(seed, i) - 1.0);
  }
  return out;
}

MeshCase finish(MeshCase c, int scale_exponent) {
  c.scale_exponent = scale_exponent;
  if (scale_exponent != 0) c.data = scaled(c.data, scale_exponent);
  c.dimension = c.data.dimension;
  return c;
}

int hex_distance(int di, int dj) {
  return (std::abs(di) + std::abs(dj) + std::abs(di + dj)) / 2;
}

}  // namespace

MeshCase interval_case(int cells, int grading_permille, int jitter_permille, std::uint32_t seed,
                       int scale_exponent) {
  cells = std::max(cells, 1);
  const double g = 1.0 + grading_permille / 1000.0;
  std::vector<double> x{0.0};
  std::vector<int> s;
  for (int i = 0; i < cells; ++i) {
    const double u = 2.0 * unit_random(seed, static_cast<std::uint64_t>(i)) - 1.0;
    const double length =
        std::max(1.0, std::round(1024.0 * std::pow(g, i) * (1.0 + jitter_permille / 1000.0 * u)));
    x.push_back(x.back() + length);
    s.insert(s.end(), {i, i + 1});
  }
  MeshCase c;
  c.data = mesh_data(1, x, s);
  c.family = grading_permille > 0 ? "1D graded" : "1D";
  c.graded = grading_permille > 0;
  c.jittered = jitter_permille > 0;
  return finish(std::move(c), scale_exponent);
}

MeshCase lattice_case(LatticeShape shape, int a, int b, int holes, int jitter_permille,
                      std::uint32_t seed, int scale_exponent) {
  a = std::max(a, 1);
  b = std::max(b, 1);
  // Axial lattice coordinates (i, j) at (i + j/2, j sqrt(3)/2).
  std::map<std::pair<int, int>, int> id;
  std::vector<std::pair<int, int>> axial;
  auto inside = [&](int i, int j) {
    if (shape == LatticeShape::parallelogram) return i >= 0 && i <= a && j >= 0 && j <= b;
    return std::abs(i) <= a && std::abs(j) <= a && std::abs(i + j) <= a;
  };
  const int lo = shape == LatticeShape::parallelogram ? 0 : -a;
  const int hi_i = a;
  const int hi_j = shape == LatticeShape::parallelogram ? b : a;
  for (int j = lo; j <= hi_j; ++j) {
    for (int i = lo; i <= hi_i; ++i) {
      if (!inside(i, j)) continue;
      id[{i, j}] = static_cast<int>(axial.size());
      axial.push_back({i, j});
    }
  }
  // Hole centres: at least two steps from the boundary (so that no boundary vertex becomes
  // a pinch point) and three from each other (so that no vertex lies between two holes).
  auto deep = [&](int i, int j) {
    for (int di = -2; di <= 2; ++di) {
      for (int dj = -2; dj <= 2; ++dj) {
        if (hex_distance(di, dj) <= 2 && !inside(i + di, j + dj)) return false;
      }
    }
    return true;
  };
  std::vector<std::pair<double, int>> candidates;
  for (std::size_t v = 0; v < axial.size(); ++v) {
    if (deep(axial[v].first, axial[v].second)) {
      candidates.push_back({unit_random(seed ^ 0x5bd1e995u, v), static_cast<int>(v)});
    }
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<int> centres;
  for (const auto& [key, v] : candidates) {
    if (static_cast<int>(centres.size()) >= holes) break;
    bool apart = true;
    for (int c : centres) {
      apart = apart &&
              hex_distance(axial[v].first - axial[c].first, axial[v].second - axial[c].second) >= 3;
    }
    if (apart) centres.push_back(v);
  }
  std::set<int> removed(centres.begin(), centres.end());

  std::vector<int> s;
  auto add = [&](std::pair<int, int> p, std::pair<int, int> q, std::pair<int, int> r) {
    if (!id.count(p) || !id.count(q) || !id.count(r)) return;
    const int u = id[p], v = id[q], w = id[r];
    if (removed.count(u) || removed.count(v) || removed.count(w)) return;
    s.insert(s.end(), {u, v, w});
  };
  // Over the whole bounding box: a triangle's lower-left lattice point may lie outside the
  // region (the hexagon's corners) while the triangle itself is inside.
  for (int j = lo - 1; j <= hi_j; ++j) {
    for (int i = lo - 1; i <= hi_i; ++i) {
      add({i, j}, {i + 1, j}, {i, j + 1});
      add({i + 1, j}, {i + 1, j + 1}, {i, j + 1});
    }
  }
  std::vector<double> x;
  for (const auto& [i, j] : axial) {
    x.push_back(i + 0.5 * j);
    x.push_back(j * std::sqrt(3.0) / 2.0);
  }
  MeshCase c;
  int amplitude = jitter_permille;
  for (;;) {
    c.data = compact(2, jitter(x, amplitude / 1000.0, seed), s);
    if (amplitude == 0 || is_acute_mesh(c.data)) break;
    amplitude /= 2;
  }
  c.family =
      std::string("2D ") + (shape == LatticeShape::parallelogram ? "parallelogram" : "hexagon");
  if (!centres.empty()) c.family += " with holes";
  c.holes = static_cast<int>(centres.size());
  c.jittered = amplitude > 0;
  return finish(std::move(c), scale_exponent);
}

MeshCase near_right_case(int nx, int ny, int margin_exponent, int scale_exponent) {
  nx = std::max(nx, 1);
  ny = std::max(ny, 1);
  const double h = 1.0 + std::ldexp(1.0, -margin_exponent);
  std::vector<double> x;
  std::vector<int> s;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      x.push_back(2.0 * i + j);
      x.push_back(j * h);
    }
  }
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      s.insert(s.end(), {id(i, j), id(i + 1, j), id(i, j + 1)});
      s.insert(s.end(), {id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  MeshCase c;
  c.data = mesh_data(2, x, s);
  c.family = "2D near-right";
  c.near_right = true;
  return finish(std::move(c), scale_exponent);
}

MeshCase conformal_case(int n, int grading_permille, int scale_exponent) {
  n = std::max(n, 1);
  const SpaceMeshData patch = equilateral_patch(n, n, 1.0 / n);
  std::vector<double> z;
  for (const Rational& q : patch.coordinates) z.push_back(nearest_double(q));
  std::vector<int> s = patch.simplices;
  MeshCase c;
  int grading = grading_permille;
  for (;;) {
    std::vector<double> w = z;
    const double k = grading / 1000.0;
    if (k != 0.0) {
      for (std::size_t v = 0; v + 1 < z.size(); v += 2) {
        const double e = std::exp(k * z[v]);
        w[v] = (e * std::cos(k * z[v + 1]) - 1.0) / k;
        w[v + 1] = e * std::sin(k * z[v + 1]) / k;
      }
    }
    c.data = mesh_data(2, w, s);
    if (grading == 0 || is_acute_mesh(c.data)) break;
    grading /= 2;
  }
  c.family = grading > 0 ? "2D conformal graded" : "2D parallelogram";
  c.graded = grading > 0;
  return finish(std::move(c), scale_exponent);
}

MeshCase icosahedral_case(int kept, int jitter_permille, std::uint32_t seed, int scale_exponent) {
  const SpaceMeshData star = icosahedral_star();
  std::vector<double> x;
  for (const Rational& q : star.coordinates) x.push_back(nearest_double(q));
  const int faces = static_cast<int>(star.simplices.size()) / 4;
  // Breadth-first order of the icosahedron's faces (adjacent: two common outer vertices).
  auto common = [&](int f, int g) {
    int shared = 0;
    for (int i = 1; i < 4; ++i) {
      for (int j = 1; j < 4; ++j) shared += star.simplices[4 * f + i] == star.simplices[4 * g + j];
    }
    return shared;
  };
  std::vector<int> order{0};
  std::vector<char> seen(faces, 0);
  seen[0] = 1;
  for (std::size_t head = 0; head < order.size(); ++head) {
    for (int g = 0; g < faces; ++g) {
      if (!seen[g] && common(order[head], g) == 2) {
        seen[g] = 1;
        order.push_back(g);
      }
    }
  }
  kept = std::clamp(kept, 1, faces);
  MeshCase c;
  for (;; ++kept) {
    std::vector<int> s;
    for (int f = 0; f < kept; ++f) {
      for (int i = 0; i < 4; ++i) s.push_back(star.simplices[4 * order[f] + i]);
    }
    int amplitude = jitter_permille;
    for (;;) {
      c.data = compact(3, jitter(x, 2.0 * amplitude / 1000.0, seed), s);
      if (amplitude == 0 || is_acute_mesh(c.data)) break;
      amplitude /= 2;
    }
    c.jittered = amplitude > 0;
    if (kept >= faces || is_acute_mesh(c.data)) break;  // a non-manifold selection: widen
  }
  c.family = kept == faces ? "3D icosahedral star" : "3D partial icosahedral star";
  return finish(std::move(c), scale_exponent);
}

MeshCase tetrahedron_case(int jitter_permille, std::uint32_t seed, int scale_exponent) {
  const std::vector<double> x = {1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1};
  const std::vector<int> s = {0, 1, 2, 3};
  MeshCase c;
  int amplitude = jitter_permille;
  for (;;) {
    c.data = mesh_data(3, jitter(x, 2.0 * amplitude / 1000.0, seed), s);
    if (amplitude == 0 || is_acute_mesh(c.data)) break;
    amplitude /= 2;
  }
  c.jittered = amplitude > 0;
  c.family = "3D tetrahedron";
  return finish(std::move(c), scale_exponent);
}

const char* field_kind_name(FieldKind kind) {
  switch (kind) {
    case FieldKind::slope:
      return "slope";
    case FieldKind::wave_speed:
      return "wave-speed";
    case FieldKind::ramp:
      return "ramp";
    case FieldKind::layered:
      return "layered";
    case FieldKind::sine:
      return "sine";
    case FieldKind::pulse:
      return "pulse";
    case FieldKind::aniso:
      return "aniso";
    case FieldKind::per_vertex:
      return "per-vertex";
  }
  return "?";
}

std::string FieldCase::spec() const {
  if (kind == FieldKind::per_vertex) return "per-vertex";
  std::string out = field_kind_name(kind);
  if (kind == FieldKind::slope || kind == FieldKind::wave_speed) {
    return out + " " + exact_decimal(parameters.at(0));
  }
  out += ":";
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    if (i > 0) out += ",";
    out += exact_decimal(parameters[i]);
  }
  return out;
}

std::vector<std::string> FieldCase::cli_arguments() const {
  switch (kind) {
    case FieldKind::slope:
      return {"--slope", exact_decimal(parameters.at(0))};
    case FieldKind::wave_speed:
      return {"--wave-speed", exact_decimal(parameters.at(0))};
    case FieldKind::per_vertex:
      return {};
    default:
      return {"--field", spec()};
  }
}

std::unique_ptr<ConeField> FieldCase::make() const {
  switch (kind) {
    case FieldKind::slope:
      return constant_slope_field(parameters.at(0));
    case FieldKind::wave_speed:
      return wave_speed_field(parameters.at(0));
    case FieldKind::per_vertex:
      return per_vertex_slope_field(vertex_slopes);
    default:
      return named_field(spec());
  }
}

FieldCase field_case(FieldKind kind, const MeshCase& mesh, const FieldKnobs& k) {
  const SpaceMesh built = SpaceMesh::build(mesh.data, {false});
  const int n = built.dimension();
  double x_lo = HUGE_VAL, x_hi = -HUGE_VAL;
  for (int v = 0; v < built.vertex_count(); ++v) {
    x_lo = std::min(x_lo, built.point(v)[0]);
    x_hi = std::max(x_hi, built.point(v)[0]);
  }
  // Fields given by a formula in x are anchored at x = 0 (the ramp's S0 is its value there):
  // keeping 0 in the range keeps S0 between the end values, hence positive.
  x_lo = std::min(x_lo, 0.0);
  x_hi = std::max(x_hi, 0.0);
  const double width = x_hi - x_lo;
  const double delta = built.largest_edge();
  const double sb = std::ldexp(1.0 + (k.mantissa & 7) / 8.0, k.slope_exponent);
  const int a = std::abs(k.a), b = std::abs(k.b), c = std::abs(k.c);
  FieldCase f;
  f.kind = kind;
  switch (kind) {
    case FieldKind::slope:
      f.parameters = {sb};
      break;
    case FieldKind::wave_speed:
      f.parameters = {std::ldexp(1.0 + (k.mantissa & 7) / 8.0, -k.slope_exponent)};
      break;
    case FieldKind::ramp: {
      // From s_b at one end of the x-range to s_far at the other (either direction).
      const double far =
          k.steep ? sb + width / delta * (1.0 + (a % 33) / 8.0) : sb * (1.0 + (a % 33) / 8.0);
      const bool rising = b % 2 == 0;
      const double slope_lo = rising ? sb : far, slope_hi = rising ? far : sb;
      const double gradient = (slope_hi - slope_lo) / width;
      f.parameters = {slope_lo - gradient * x_lo, gradient};
      f.lipschitz = std::fabs(gradient);
      break;
    }
    case FieldKind::layered: {
      const double s1 = sb;
      const double s2 = k.steep ? sb + 1.0 + (a % 4) : std::ldexp(sb, (a % 5) - 2);
      const double x0 = x_lo + width * ((b % 9) + 1) / 10.0;
      const double w = k.steep ? delta / (4.0 * (1 + c % 4)) : width * ((c % 8) + 1) / 8.0;
      f.parameters = {s1, s2, x0, w};
      f.lipschitz = 1.5 * std::fabs(s2 - s1) / w;
      break;
    }
    case FieldKind::sine: {
      const double s0 = k.steep ? std::max(sb, 1.0) : sb;
      const double amplitude = k.steep ? 0.875 : (a % 10) / 11.0;
      const double frequency = (1 + b % 4) / (k.steep ? delta : width);
      f.parameters = {s0, amplitude, frequency};
      // d/dx_i of sin(2 pi K (x + y + z)): the gradient has norm 2 pi K sqrt(n).
      f.lipschitz = s0 * amplitude * 2.0 * M_PI * frequency * std::sqrt(double(n));
      break;
    }
    case FieldKind::pulse: {
      const double amplitude = (a % 10) / 11.0;
      const double frequency = (1 + b % 8) * (k.steep ? 8.0 : 1.0) / (delta * sb);
      f.parameters = {sb, amplitude, frequency};
      f.lipschitz = sb * amplitude * frequency;  // in time
      break;
    }
    case FieldKind::aniso: {
      const double ratio = std::ldexp(1.0 + (b % 4) / 8.0, (a % 5) - 2);
      f.parameters = {sb, ratio, (c % 16) * M_PI / 16.0};
      break;
    }
    case FieldKind::per_vertex: {
      const double spread = k.steep ? 2.0 * (1 + a % 4) : sb * (a % 9) / 4.0;
      for (int v = 0; v < built.vertex_count(); ++v) {
        f.vertex_slopes.push_back(sb + spread * unit_random(k.seed, static_cast<std::uint64_t>(v)));
      }
      // The slopes are interpolated linearly: the constant is the largest edge difference
      // quotient.
      for (int v = 0; v < built.vertex_count(); ++v) {
        for (int q : built.neighbours(v)) {
          double d2 = 0.0;
          for (int j = 0; j < n; ++j) {
            const double d = built.point(v)[j] - built.point(q)[j];
            d2 += d * d;
          }
          f.lipschitz = std::max(
              f.lipschitz, std::fabs(f.vertex_slopes[v] - f.vertex_slopes[q]) / std::sqrt(d2));
        }
      }
      break;
    }
  }
  f.steep = f.lipschitz * delta >= 1.0;
  return f;
}

PitchOptions Scenario::options() const {
  PitchOptions o;
  o.end_time = end_time;
  o.heuristic = heuristic;
  o.split_1d = split_1d;
  return o;
}

double smallest_vertex_slope(const SpaceMesh& mesh, const ConeField& field,
                             const std::vector<double>& times) {
  double smallest = HUGE_VAL;
  const int n = mesh.dimension();
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    if (!mesh.active(v)) continue;
    const Cone c = field.at(v, mesh.point(v), times.empty() ? 0.0 : times[v]);
    double s = c.slope / c.speed;
    if (!c.isotropic) {
      // g^T M g <= s^2 holds for every |g| <= s / sqrt(lambda_max(M)), and lambda_max of a
      // positive definite matrix is at most its trace.
      double trace = 0.0;
      for (int i = 0; i < n; ++i) trace += c.metric[packed_index(i, i)];
      s /= std::sqrt(trace);
    }
    smallest = std::min(smallest, s);
  }
  return smallest;
}

namespace {

template <int Dim>
bool front_is_causal(const SpaceMesh& mesh, const ConeField& field,
                     const std::vector<double>& times) {
  for (int s = 0; s < mesh.simplex_count(); ++s) {
    FaceCoordinates<Dim, double> face{};
    std::array<Cone, Dim + 1> cones{};
    for (int i = 0; i <= Dim; ++i) {
      const int v = mesh.simplex(s)[i];
      for (int j = 0; j < Dim; ++j) face.space[i][j] = mesh.point(v)[j];
      face.time[i] = times[v];
      cones[i] = field.at(v, mesh.point(v), times[v]);
    }
    if (!face_is_causal<Dim, double, double>(face, cones)) return false;
  }
  return true;
}

}  // namespace

std::vector<double> causal_front(const SpaceMesh& mesh, const ConeField& field, int amplitude,
                                 std::uint32_t seed) {
  if (amplitude <= 0) return {};
  const double bound = mesh.smallest_height() * smallest_vertex_slope(mesh, field, {}) / amplitude;
  double unit = std::ldexp(1.0, std::ilogb(bound) - 1);
  std::vector<int> steps(mesh.vertex_count());
  bool some_step = false;
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    steps[v] = std::min(amplitude, static_cast<int>(unit_random(seed, v) * (amplitude + 1)));
    some_step = some_step || steps[v] > 0;
  }
  if (!some_step) return {};
  for (int attempt = 0; attempt < 60; ++attempt, unit /= 2.0) {
    std::vector<double> times(mesh.vertex_count());
    for (int v = 0; v < mesh.vertex_count(); ++v) times[v] = unit * steps[v];
    const bool causal = with_dimension(mesh.dimension(), [&](auto d) {
      return front_is_causal<decltype(d)::value>(mesh, field, times);
    });
    if (causal) return times;
  }
  return {};
}

double slab_end(const SpaceMesh& mesh, const ConeField& field, const std::vector<double>& times,
                int quarters) {
  double highest = 0.0;
  for (double t : times) highest = std::max(highest, t);
  const double rise =
      std::max(quarters, 1) / 4.0 * mesh.largest_edge() * smallest_vertex_slope(mesh, field, times);
  return highest + rise;
}

std::string describe(const Scenario& sc) {
  std::ostringstream out;
  const MeshCase& m = sc.mesh;
  out << m.family << ": " << m.data.vertex_count() << " vertices, " << m.data.simplex_count()
      << " simplices, scale 2^" << m.scale_exponent << (m.jittered ? ", jittered" : "")
      << (m.holes ? ", " + std::to_string(m.holes) + " holes" : "") << "; field " << sc.field.spec()
      << " (Lipschitz " << sc.field.lipschitz << (sc.field.steep ? ", steep" : "") << "); front "
      << (sc.flat() ? "flat" : "non-flat") << "; T = " << exact_decimal(sc.end_time)
      << "; heuristic " << heuristic_name(sc.heuristic) << (sc.split_1d ? "; split" : "");
  return out.str();
}

}  // namespace tents::support
