#include "property_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "tents/mesh/dimension.hpp"
#include "tents/number/error.hpp"
#include "tents/number/format.hpp"
#include "tents/predicates/causal_face.hpp"
#include "tents/predicates/orientation.hpp"

namespace tents::properties {

std::string current_test_name() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  if (!info) return "unknown";
  return std::string(info->test_suite_name()) + "." + info->name();
}

void fail_case(const Scenario& scenario, const std::string& what) {
  const std::string dir = support::save_counterexample(current_test_name(), scenario, what);
  RC_LOG() << "counterexample written to " << dir << "\n";
  RC_FAIL(what + "\n  case: " + support::describe(scenario) + "\n  files: " + dir);
}

void run_case(const Scenario& scenario, const std::function<void()>& body) {
  try {
    body();
  } catch (const InputError& e) {
    // Spelled out rather than InputError::located(): GCC 12 warns (-Wrestrict, a false
    // positive) when that inline "..." + std::string is inlined here.
    std::string message = "InputError: ";
    message.append(e.file()).append(":").append(std::to_string(e.line())).append(": ");
    message.append(e.what());
    fail_case(scenario, message);
  } catch (const std::exception& e) {
    fail_case(scenario, std::string("exception: ") + e.what());
  }
}

void classify(const Scenario& sc) {
  const auto& m = sc.mesh;
  RC_TAG(std::to_string(m.dimension) + "D");
  RC_CLASSIFY(m.graded, "graded");
  RC_CLASSIFY(m.jittered, "jittered");
  RC_CLASSIFY(m.near_right, "near-right");
  RC_CLASSIFY(m.holes > 0, "holes");
  RC_CLASSIFY(m.family.rfind("3D A15 block", 0) == 0, "A15 block");
  RC_CLASSIFY(m.scale_exponent != 0, "scaled");
  RC_CLASSIFY(
      sc.field.kind != support::FieldKind::slope && sc.field.kind != support::FieldKind::wave_speed,
      "non-uniform");
  RC_CLASSIFY(sc.field.steep, "steep");
  RC_CLASSIFY(!sc.flat(), "non-flat front");
}

std::unique_ptr<Pitched> pitch_scenario(const Scenario& sc) {
  auto out = std::unique_ptr<Pitched>(
      new Pitched{SpaceMesh::build(sc.mesh.data, {true}), sc.field.make(), {}, {}});
  out->result = pitch_slab(out->mesh, *out->field, sc.initial_times, 0.0, sc.options(), out->sink);
  return out;
}

verify::Certificate certify_sink(const CollectingSink& sink, std::optional<long> max_group,
                                 std::optional<Rational> domain_volume) {
  verify::CertifyOptions options;
  options.max_group = max_group;
  options.domain_volume = std::move(domain_volume);
  return verify::certify(support::to_spacetime_data(sink), options);
}

verify::Certificate certify_pitched(const Pitched& run, const Scenario& sc,
                                    std::optional<long> max_group) {
  verify::CertifyOptions options;
  options.max_group = max_group;
  if (run.result.completed) {
    SpaceMeshData domain;
    domain.file = "scenario";
    domain.dimension = run.mesh.dimension();
    for (int v = 0; v < run.mesh.vertex_count(); ++v) {
      for (const double x : run.mesh.point(v)) domain.coordinates.push_back(to_rational(x));
      domain.vertex_lines.push_back(0);
    }
    for (int s = 0; s < run.mesh.simplex_count(); ++s) {
      for (const int v : run.mesh.simplex(s)) domain.simplices.push_back(v);
      domain.simplex_lines.push_back(0);
    }
    if (sc.flat()) {
      options.t0 = Rational(0);  // pitch_scenario starts a flat front at 0
    } else {
      domain.times.emplace();
      for (const double t : sc.initial_times) domain.times->push_back(to_rational(t));
    }
    options.t1 = to_rational(sc.end_time);
    options.domain = std::move(domain);
  }
  return verify::certify(support::to_spacetime_data(run.sink), options);
}

Rational expected_slab_volume(const SpaceMesh& mesh, const std::vector<double>& times,
                              double end_time) {
  return with_dimension(mesh.dimension(), [&](auto d) {
    constexpr int Dim = decltype(d)::value;
    Rational total = 0;
    const Rational end = to_rational(end_time);
    for (int s = 0; s < mesh.simplex_count(); ++s) {
      SimplexPoints<Dim, double> p{};
      Rational mean_time = 0;
      for (int i = 0; i <= Dim; ++i) {
        const int v = mesh.simplex(s)[i];
        for (int j = 0; j < Dim; ++j) p[i][j] = mesh.point(v)[j];
        if (!times.empty()) mean_time += to_rational(times[v]);
      }
      mean_time /= Dim + 1;
      Rational measure = orientation_determinant<Rational, Dim>(p);
      if (measure < 0) measure = -measure;
      for (int k = 2; k <= Dim; ++k) measure /= k;
      total += measure * (end - mean_time);
    }
    return total;
  });
}

namespace {

template <int Dim>
double smallest_foot_weight_in(const SpaceMesh& mesh) {
  if constexpr (Dim == 1) {
    return 1.0;
  } else {
    double smallest = 1.0;
    for (int s = 0; s < mesh.simplex_count(); ++s) {
      const auto ids = mesh.simplex(s);
      for (int omit = 0; omit <= Dim; ++omit) {
        // Facet vertices q_0..q_{Dim-1}; F = q_0 + sum_j mu_j (q_j - q_0) is the orthogonal
        // projection of p: the Gram system G mu = b.
        std::array<std::array<double, Dim>, Dim> q{};
        int k = 0;
        for (int i = 0; i <= Dim; ++i) {
          if (i == omit) continue;
          for (int j = 0; j < Dim; ++j) q[k][j] = mesh.point(ids[i])[j];
          ++k;
        }
        std::array<double, Dim> p{};
        for (int j = 0; j < Dim; ++j) p[j] = mesh.point(ids[omit])[j];
        constexpr int M = Dim - 1;
        std::array<std::array<double, M>, M> gram{};
        std::array<double, M> rhs{};
        for (int a = 0; a < M; ++a) {
          for (int b = 0; b < M; ++b) {
            for (int j = 0; j < Dim; ++j)
              gram[a][b] += (q[a + 1][j] - q[0][j]) * (q[b + 1][j] - q[0][j]);
          }
          for (int j = 0; j < Dim; ++j) rhs[a] += (p[j] - q[0][j]) * (q[a + 1][j] - q[0][j]);
        }
        std::array<double, M> mu{};
        if constexpr (M == 1) {
          mu[0] = rhs[0] / gram[0][0];
        } else {
          const double det = gram[0][0] * gram[1][1] - gram[0][1] * gram[1][0];
          mu[0] = (rhs[0] * gram[1][1] - gram[0][1] * rhs[1]) / det;
          mu[1] = (gram[0][0] * rhs[1] - gram[1][0] * rhs[0]) / det;
        }
        double rest = 1.0;
        for (double m : mu) {
          smallest = std::min(smallest, m);
          rest -= m;
        }
        smallest = std::min(smallest, rest);
      }
    }
    return smallest;
  }
}

template <int Dim>
bool tent_faces_causal_in(const SpaceMesh& mesh, const std::vector<double>& times,
                          const std::vector<Cone>& cones, int p, double t, const Cone* apex_cone) {
  for (int element : mesh.star(p)) {
    FaceCoordinates<Dim, double> face{};
    std::vector<Cone> face_cones;
    const auto ids = mesh.simplex(element);
    for (int i = 0; i <= Dim; ++i) {
      const int v = ids[i];
      for (int j = 0; j < Dim; ++j) face.space[i][j] = mesh.point(v)[j];
      face.time[i] = v == p ? t : times[v];
      if (v != p) face_cones.push_back(cones[v]);
    }
    if (apex_cone) face_cones.push_back(*apex_cone);
    if (!face_is_causal<Dim, double, double>(face, face_cones)) return false;
  }
  return true;
}

}  // namespace

double smallest_foot_weight(const SpaceMesh& mesh) {
  return with_dimension(mesh.dimension(),
                        [&](auto d) { return smallest_foot_weight_in<decltype(d)::value>(mesh); });
}

double lemma1_height_bound(const SpaceMesh& mesh, double smallest_slope) {
  return smallest_foot_weight(mesh) * mesh.smallest_height() * smallest_slope;
}

bool tent_faces_causal(const SpaceMesh& mesh, const std::vector<double>& times,
                       const std::vector<Cone>& cones, int p, double t, const Cone* apex_cone) {
  return with_dimension(mesh.dimension(), [&](auto d) {
    return tent_faces_causal_in<decltype(d)::value>(mesh, times, cones, p, t, apex_cone);
  });
}

std::vector<FaceUse> faces_of(const CollectingSink& sink) {
  std::map<std::vector<long>, std::vector<long>> table;
  for (std::size_t s = 0; s < sink.simplices.size(); ++s) {
    const auto& simplex = sink.simplices[s];
    for (std::size_t drop = 0; drop < simplex.size(); ++drop) {
      std::vector<long> face;
      for (std::size_t i = 0; i < simplex.size(); ++i) {
        if (i != drop) face.push_back(simplex[i]);
      }
      std::sort(face.begin(), face.end());
      table[face].push_back(static_cast<long>(s));
    }
  }
  std::vector<FaceUse> out;
  out.reserve(table.size());
  for (auto& [face, simplices] : table) out.push_back({face, simplices});
  return out;
}

int side_in_time(const CollectingSink& sink, const std::vector<long>& face, long simplex) {
  long opposite = -1;
  for (long v : sink.simplices[simplex]) {
    if (std::find(face.begin(), face.end(), v) == face.end()) opposite = v;
  }
  return with_dimension(sink.dimension, [&](auto d) {
    constexpr int Dim = decltype(d)::value;
    FaceCoordinates<Dim, double> f{};
    for (int i = 0; i <= Dim; ++i) {
      for (int j = 0; j < Dim; ++j) f.space[i][j] = sink.vertices[face[i]][j];
      f.time[i] = sink.vertices[face[i]][Dim];
    }
    const FaceGradient<Rational, Dim> g = face_gradient<Rational, Dim>(f);
    if (g.det == 0) return 0;
    // t_o - phi(y_o) = (det (t_o - t_0) - w . (y_o - y_0)) / det, with w = det * gradient.
    const auto& o = sink.vertices[opposite];
    Rational lift = g.det * (to_rational(o[Dim]) - to_rational(f.time[0]));
    for (int j = 0; j < Dim; ++j) lift -= g.w[j] * (to_rational(o[j]) - to_rational(f.space[0][j]));
    return lift.sign() * g.det.sign();
  });
}

}  // namespace tents::properties
