// End-to-end target for the pitcher: a small acute mesh (1D: 2..12 points; 2D: a jittered
// equilateral patch; 3D: a jittered icosahedral star), a valid cone field and a slab end
// from the bytes, optionally scaled by 2^e (e in [-1000, 1000], space and time together, so
// the same cones) and/or moved to a far start (+-1e300, 2e77, +-1e15, 2^+-1000); pitch_slab
// must complete, and its output must certify (non-zero volumes, conforming, acyclic, k <=
// the largest star, volume = measure x height on a flat front).
// A mesh the jitter made non-acute is rejected by SpaceMesh::build (InputError): skipped;
// a non-causal initial front is rejected by make_pitcher (InputError): skipped. With an
// anisotropic or a time-dependent cone, or on a coarse slab (a double's ulp there within 2^20
// of a tent layer, where no double apex need exist), the front may legally get stuck, but
// only when no front vertex has a causal apex left (checked by sampling, the double right
// above the base included); the partial mesh must certify. No input may hang (libFuzzer's
// -timeout) or throw anything but InputError.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "check.hpp"
#include "fuzz_input.hpp"
#include "tents/field/cone_field.hpp"
#include "tents/mesh/dimension.hpp"
#include "tents/mesh/space_mesh.hpp"
#include "tents/number/error.hpp"
#include "tents/pitch/pitch_slab.hpp"
#include "tents/predicates/causal_face.hpp"
#include "tents/predicates/orientation.hpp"
#include "tents/support/acute_meshes.hpp"
#include "tents/verify/certify.hpp"

namespace {

using namespace tents;
using tents::fuzz::require;

// More tents than this for the slab heights chosen below means the front is not advancing.
constexpr long kTentBudget = 4000;
// The box rule's tents are shorter (and non-acute meshes may have tiny boxes).
constexpr long kRuleTentBudget = 10000;

struct TooManyTents {};

// Keeps the space-time mesh (written here rather than taken from verify/support, so that
// the conversion to certifier input is a second, independent implementation).
struct Sink final : TentSink {
  int n = 0;
  std::vector<double> points;  // n + 1 per vertex
  std::vector<Cone> cones;
  std::vector<long> simplices;
  long tents = 0;
  std::map<std::vector<double>, long> front;  // the newest vertex above each space point
  long add_vertex(std::span<const double> x, double t, const Cone& cone) override {
    n = static_cast<int>(x.size());
    front[std::vector<double>(x.begin(), x.end())] = static_cast<long>(cones.size());
    points.insert(points.end(), x.begin(), x.end());
    points.push_back(t);
    cones.push_back(cone);
    return static_cast<long>(cones.size()) - 1;
  }
  long budget = kTentBudget;
  void add_tent(const TentView& tent) override {
    if (++tents > budget) throw TooManyTents{};
    require(tent.simplex_size == n + 2, "sink: wrong simplex size");
    simplices.insert(simplices.end(), tent.simplices.begin(), tent.simplices.end());
  }
  SpaceTimeMeshData data() const {
    SpaceTimeMeshData out;
    out.file = "pitched";
    out.space_dimension = n;
    for (const double x : points) out.coordinates.push_back(to_rational(x));
    out.vertex_lines.assign(cones.size(), 0);
    for (const long id : simplices) out.simplices.push_back(static_cast<int>(id));
    out.simplex_lines.assign(simplices.size() / (n + 2), 0);
    std::vector<Rational> slopes, metrics;
    bool anisotropic = false;
    for (const Cone& c : cones) {
      // speed^2 g^T M g <= slope^2  <=>  g^T M g <= (slope / speed)^2, exactly.
      slopes.push_back(to_rational(c.slope) / to_rational(c.speed));
      anisotropic = anisotropic || !c.isotropic;
      for (int i = 0; i < n * (n + 1) / 2; ++i) {
        metrics.push_back(to_rational(c.isotropic ? Cone().metric[i] : c.metric[i]));
      }
    }
    out.slopes = std::move(slopes);
    if (anisotropic) out.metrics = std::move(metrics);
    return out;
  }
};

// After an early stop: does some legal front vertex (below T, no lower neighbour) have a
// causal apex? Sampled on a linear and a geometric grid above it, with the cone evaluated at
// each candidate time as pitch_slab does. If so, the kernel gave up although it could go on.
template <int Dim>
bool causal_apex_exists(const SpaceMesh& mesh, const ConeField& field, const Sink& sink,
                        double end_time) {
  const auto time = [&](long id) { return sink.points[id * (Dim + 1) + Dim]; };
  std::vector<long> top(mesh.vertex_count(), -1);
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    const auto x = mesh.point(v);
    top[v] = sink.front.at(std::vector<double>(x.begin(), x.end()));
  }
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    const double bottom = time(top[v]);
    bool legal = mesh.active(v) && bottom < end_time;
    for (const int q : mesh.neighbours(v)) legal = legal && time(top[q]) >= bottom;
    for (int k = 0; legal && k <= 1000; ++k) {
      const double fraction = k < 500 ? (k + 1) / 500.0 : std::ldexp(1.0, -(k - 499) / 10);
      // The last probe is the double right above the base: at a coarse slab the only one.
      const double t =
          k == 1000 ? std::nextafter(bottom, HUGE_VAL) : bottom + (end_time - bottom) * fraction;
      if (t > end_time) continue;
      if (!(t > bottom)) continue;
      const Cone apex_cone = field.at(v, mesh.point(v), t);
      bool causal = true;
      for (const int element : mesh.star(v)) {
        FaceCoordinates<Dim, double> face{};
        std::vector<Cone> cones = {apex_cone};
        for (int i = 0; i <= Dim; ++i) {
          const int w = mesh.simplex(element)[i];
          for (int j = 0; j < Dim; ++j) face.space[i][j] = mesh.point(w)[j];
          face.time[i] = w == v ? t : time(top[w]);
          if (w != v) cones.push_back(sink.cones[top[w]]);
        }
        causal = causal && face_is_causal<Dim, double, double>(face, std::span<const Cone>(cones));
      }
      if (causal) return true;
    }
  }
  return false;
}

std::string text(double v) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
}

SpaceMeshData fuzz_mesh(fuzz::FuzzInput& in) {
  const int kind = in.byte() % 4;
  const double h = std::ldexp(1.0, in.range(-8, 8));
  std::vector<double> x;
  std::vector<int> simplices;
  int dim = 1;
  if (kind <= 1) {  // 1D: increasing points, steps from 1/16 to 4 (times h)
    const int count = in.range(2, 12);
    double at = in.unit_range(-2, 2) * h;
    for (int i = 0; i < count; ++i) {
      x.push_back(at);
      at += h * (1 + in.byte() % 64) / 16.0;
      if (i > 0) simplices.insert(simplices.end(), {i - 1, i});
    }
  } else {
    SpaceMeshData base;
    if (kind == 2) {
      const int nx = in.range(1, 3);
      const int ny = in.range(1, 3);
      base = support::equilateral_patch(nx, ny, h);
    } else {
      base = support::icosahedral_star();
    }
    dim = base.dimension;
    const double jitter = (in.byte() % 4) * 0.02 * h;
    for (const Rational& c : base.coordinates) {
      x.push_back(nearest_double(c) * (kind == 3 ? h : 1.0) + jitter * (in.byte() - 127.5) / 128);
    }
    simplices = base.simplices;
  }
  const double offset = in.flag() ? in.unit_range(-100, 100) : 0.0;
  for (double& c : x) c += offset;
  return support::mesh_data(dim, x, simplices);
}

struct FieldChoice {
  std::unique_ptr<ConeField> field;
  double smallest_slope = 0;  // a lower bound of slope / speed over the mesh
  // Progress is guaranteed on meshes acute in the metric of the cone; an anisotropic cone
  // distorts angles, so a Euclidean-acute mesh may leave no causal apex: stuck is legal.
  bool may_get_stuck = false;
};

// The field's kind and parameters as decoded (in the byte order of the first campaigns, so
// that their corpus and regressions keep their meaning); built once the scale is known.
struct FieldParameters {
  int kind = 0;
  double s = 1, a = 0, k = 0, s2 = 1, x0 = 0, w = 1, r = 1, theta = 0;
  std::vector<double> slopes;
};

FieldParameters decode_field(fuzz::FuzzInput& in, const SpaceMesh& mesh) {
  FieldParameters f;
  f.kind = in.byte() % 8;
  f.s = in.unit_range(0.05, 20);
  switch (f.kind) {
    case 2:
      for (int v = 0; v < mesh.vertex_count(); ++v) f.slopes.push_back(in.unit_range(0.1, 10));
      break;
    case 3:
      f.k = in.unit_range(-2, 2);
      break;
    case 4:
      f.a = in.unit_range(-0.9, 0.9);
      f.k = in.unit_range(0, 3);
      break;
    case 5:
      f.a = in.unit_range(-0.9, 0.9);
      f.w = in.unit_range(0, 10);
      break;
    case 6:
      f.r = in.unit_range(0.2, 5);
      f.theta = in.unit_range(-4, 4);
      break;
    case 7:
      f.s2 = in.unit_range(0.05, 20);
      f.x0 = in.unit_range(-2, 2);
      f.w = in.unit_range(0.01, 2);
      break;
    default:
      break;
  }
  return f;
}

// The field on a mesh whose space and time were scaled by 2^e: the same cones at the same
// scaled points (ramp's K, sine's K and pulse's W scale by 2^-e, layered's X0 and W by 2^e).
FieldChoice build_field(const FieldParameters& f, const SpaceMesh& mesh, int e) {
  const double s = f.s;
  switch (f.kind) {
    case 0:
      return {constant_slope_field(s), s};
    case 1:
      return {wave_speed_field(s), 1 / s};
    case 2:
      return {per_vertex_slope_field(f.slopes),
              *std::min_element(f.slopes.begin(), f.slopes.end())};
    case 3: {  // ramp S0 + K x: only where it stays positive at every vertex
      const double k = std::ldexp(f.k, -e);
      double smallest = HUGE_VAL;
      for (int v = 0; v < mesh.vertex_count(); ++v) {
        smallest = std::min(smallest, s + k * mesh.point(v)[0]);
      }
      if (!(smallest > 0.01)) return {};
      return {named_field("ramp:" + text(s) + "," + text(k)), smallest};
    }
    case 4:
      return {named_field("sine:" + text(s) + "," + text(f.a) + "," + text(std::ldexp(f.k, -e))),
              s * (1 - std::fabs(f.a))};
    case 5:
      // A cone that tightens in time can leave no causal apex above a base whose faces sit
      // on the older, wider cone: then the kernel may stop (exit 1). It may not stop while a
      // causal apex exists (regressions pulse-adjust-*: it did, see causal_apex_exists).
      return {named_field("pulse:" + text(s) + "," + text(f.a) + "," + text(std::ldexp(f.w, -e))),
              s * (1 - std::fabs(f.a)), true};
    case 6:
      return {named_field("aniso:" + text(s) + "," + text(f.r) + "," + text(f.theta)),
              s * std::min(1.0, f.r), true};
    default:
      return {named_field("layered:" + text(s) + "," + text(f.s2) + "," +
                          text(std::ldexp(f.x0, e)) + "," + text(std::ldexp(f.w, e))),
              std::min(s, f.s2)};
  }
}

// x 2^e when that is exact (no overflow, no loss to subnormals).
std::optional<double> scaled_exactly(double x, int e) {
  const double y = std::ldexp(x, e);
  if (!std::isfinite(y) || std::ldexp(y, -e) != x) return std::nullopt;
  return y;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::FuzzInput in(data, size);
  SpaceMeshData space = fuzz_mesh(in);
  SpaceMesh mesh;
  // A jitter that makes the mesh non-acute leaves it to the modes that take any mesh (the
  // mode is decoded last; old inputs decode to the paper's mode and are skipped as before).
  bool acute = true;
  try {
    mesh = SpaceMesh::build(space, MeshOptions{true});
  } catch (const NonAcuteError&) {
    acute = false;
    try {
      mesh = SpaceMesh::build(space, MeshOptions{false});
    } catch (const InputError&) {
      return 0;
    }
  } catch (const InputError&) {
    return 0;  // degenerate
  }
  const FieldParameters parameters = decode_field(in, mesh);
  FieldChoice choice = build_field(parameters, mesh, 0);
  if (!choice.field) return 0;

  PitchOptions options;
  options.heuristic = static_cast<Heuristic>(in.byte() % 4);
  options.split_1d = mesh.dimension() == 1 && in.flag();
  static constexpr double kStarts[] = {0.0, 1.0, -1.0, 0.5, 1000.0};
  double start = kStarts[in.byte() % 5];
  // Slab heights of up to ~4 tent layers at the smallest slope and edge.
  double layer = choice.smallest_slope * mesh.smallest_height();
  options.end_time = start + layer * in.range(1, 32) / 8.0;
  if (!(options.end_time > start)) return 0;
  std::vector<double> initial;
  if (in.flag()) {  // a non-flat front below T, usually causal
    for (int v = 0; v < mesh.vertex_count(); ++v) {
      initial.push_back(start + layer * 0.4 * (in.byte() / 255.0));
    }
  }

  // Extreme scales and starts (read last, so that inputs of the first campaigns decode as
  // they did): space and time scaled by 2^e exactly (the same slab, the same cones), and/or
  // the slab moved to a start where a double's ulp may be as large as a tent.
  const int extreme = in.byte() % 4;
  if ((extreme & 1) != 0) {
    const int e = in.range(-1000, 1000);
    for (Rational& c : space.coordinates) {
      const auto x = scaled_exactly(nearest_double(c), e);
      if (!x) return 0;
      c = to_rational(*x);
    }
    try {
      mesh = SpaceMesh::build(space, MeshOptions{acute});
    } catch (const InputError&) {
      return 0;
    }
    const auto scaled_start = scaled_exactly(start, e);
    const auto scaled_end = scaled_exactly(options.end_time, e);
    if (!scaled_start || !scaled_end) return 0;
    start = *scaled_start;
    options.end_time = *scaled_end;
    for (double& t : initial) {
      const auto scaled = scaled_exactly(t, e);
      if (!scaled) return 0;
      t = *scaled;
    }
    layer = std::ldexp(layer, e);
    choice = build_field(parameters, mesh, e);
    if (!choice.field) return 0;
  }
  if ((extreme & 2) != 0) {
    static constexpr double kFarStarts[] = {-1e300, 1e300, 1e15,     -1e15,      2e77,
                                            -2,     3,     0x1p1000, -0x1p-1000, 0x1p-1000};
    const double far = kFarStarts[in.byte() % 10];
    const double height = options.end_time - start;
    for (double& t : initial) t = far + (t - start);
    start = far;
    options.end_time = far + height;
    if (!(options.end_time > start) || !std::isfinite(options.end_time)) return 0;
  }
  // The progress rule (read last of all): the paper's on acute meshes only.
  static constexpr ProgressMode kModes[] = {
      ProgressMode::paper,    ProgressMode::box,           ProgressMode::hybrid,
      ProgressMode::erickson, ProgressMode::ngstents_edge, ProgressMode::ngstents_vol};
  options.mode = kModes[in.byte() % 6];
  if (!acute && options.mode == ProgressMode::paper) return 0;
  const bool proved_progress = options.mode == ProgressMode::paper ||
                               options.mode == ProgressMode::box ||
                               options.mode == ProgressMode::hybrid;

  // Coarse: a double's ulp at the slab is within 2^20 of a tent layer, so the front may
  // legally stop (no double apex above a base) and may need many tents.
  const double far_end = std::max(std::fabs(start), std::fabs(options.end_time));
  const bool coarse = std::ldexp(std::nextafter(far_end, HUGE_VAL) - far_end, 20) > layer;

  Sink sink;
  if (options.mode != ProgressMode::paper) sink.budget = kRuleTentBudget;
  SlabResult result;
  try {
    result = pitch_slab(mesh, *choice.field, initial, start, options, sink);
  } catch (const TooManyTents&) {
    if (coarse || options.mode != ProgressMode::paper) return 0;
    fuzz::finding("pitcher: more tents than the slab height allows (no progress?)");
  } catch (const InputError&) {
    require(!initial.empty(), "pitch_slab rejected a flat front");
    return 0;
  } catch (const FieldError&) {
    // The hybrid refuses a field that changes in time; every other mode takes every field.
    require(options.mode == ProgressMode::hybrid, "pitch_slab refused the field");
    return 0;
  }
  if (options.mode == ProgressMode::box) {
    // docs/progress-rules.md, Lemma B3 and Theorem B.
    require(result.stats.below_rule_ceiling == 0, "box: an apex below the box's ceiling");
    if (result.tent_bound) {
      require(result.stats.tents <= *result.tent_bound, "box: more tents than its bound");
    }
  }
  if (options.mode == ProgressMode::hybrid && result.tent_bound) {
    require(result.stats.tents <= *result.tent_bound, "hybrid: more tents than its bound");
  }
  if (!result.completed && options.mode != ProgressMode::paper) {
    // box and hybrid stop only where the doubles cannot hold a box (coarse) or the initial
    // front breaks the box invariant (then they promise nothing: no tent bound).
    require(!proved_progress || coarse || !result.tent_bound,
            "box/hybrid stalled although their proof says they reach T");
  } else if (!result.completed) {
    require(choice.may_get_stuck || coarse, "pitch_slab did not complete on an acute mesh");
    const bool could_go_on = with_dimension(mesh.dimension(), [&](auto d) {
      return causal_apex_exists<decltype(d)::value>(mesh, *choice.field, sink, options.end_time);
    });
    require(!could_go_on, "pitch_slab stopped although a front vertex has a causal apex");
  }
  // A front stopped before its first tent (a coarse slab): an empty mesh, never CERTIFIED.
  if (sink.simplices.empty()) return 0;
  for (std::size_t s = 0; s * (sink.n + 2) < sink.simplices.size(); ++s) {
    const long* ids = sink.simplices.data() + s * (sink.n + 2);
    int sign = 0;
    if (sink.n == 1) {
      SimplexPoints<2, double> p{};
      for (int i = 0; i < 3; ++i) p[i] = {sink.points[ids[i] * 2], sink.points[ids[i] * 2 + 1]};
      sign = orientation_sign<2>(p);
    } else if (sink.n == 2) {
      SimplexPoints<3, double> p{};
      for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 3; ++j) p[i][j] = sink.points[ids[i] * 3 + j];
      }
      sign = orientation_sign<3>(p);
    } else {
      SimplexPoints<4, double> p{};
      for (int i = 0; i < 5; ++i) {
        for (int j = 0; j < 4; ++j) p[i][j] = sink.points[ids[i] * 4 + j];
      }
      sign = orientation_sign<4>(p);
    }
    require(sign > 0, "pitcher emitted a simplex that is not positively oriented");
  }

  verify::CertifyOptions check;
  check.max_group = mesh.largest_star();
  if (initial.empty() && result.completed) check.domain_volume = mesh.measure();
  const verify::Certificate c = verify::certify(sink.data(), check);
  require(c.zero_volume == 0, "pitched mesh: zero-volume simplex");
  require(c.nonconforming_faces == 0, "pitched mesh: non-conforming face");
  require(c.acyclic, "pitched mesh: the group graph has a cycle");
  require(c.k_ok == true, "pitched mesh: a group larger than the largest star");
  require(c.volume_ok.value_or(true), "pitched mesh: volume != measure x slab height");
  require(c.certified, "pitched mesh does not certify");
  require(c.k == result.stats.largest_group, "pitcher's k differs from the certifier's");
  return 0;
}
