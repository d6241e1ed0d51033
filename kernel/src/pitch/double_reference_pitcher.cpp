#include "tents/pitch/double_reference_pitcher.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <stdexcept>
#include <utility>
#include <vector>

#include "tents/predicates/linear_algebra.hpp"

namespace tents {
namespace {

// One element of a vertex's star, seen from that vertex v: with R the rows x_i - x_v of the
// other vertices, the face's time gradient at apex time t is g = R^-1 (t_i) + t d, where
// d = -R^-1 (1, ..., 1). Fixed by the mesh, so computed once.
template <int Dim>
struct StarElement {
  std::array<int, Dim> others;
  Matrix<double, Dim> inverse;
  std::array<double, Dim> d;
  double d_squared;
};

template <int Dim>
std::vector<StarElement<Dim>> star_elements(const SpaceMesh& mesh, int v) {
  std::vector<StarElement<Dim>> out;
  for (const int s : mesh.star(v)) {
    StarElement<Dim> e{};
    Matrix<double, Dim> rows{};
    int k = 0;
    for (const int u : mesh.simplex(s)) {
      if (u == v) continue;
      e.others[k] = u;
      for (int j = 0; j < Dim; ++j) rows[k][j] = mesh.point(u)[j] - mesh.point(v)[j];
      ++k;
    }
    const double det = determinant<double, Dim>(rows);
    const Matrix<double, Dim> adj = adjugate<double, Dim>(rows);
    e.d_squared = 0.0;
    for (int i = 0; i < Dim; ++i) {
      double sum = 0.0;
      for (int j = 0; j < Dim; ++j) {
        e.inverse[i][j] = adj[i][j] / det;
        sum += e.inverse[i][j];
      }
      e.d[i] = -sum;
      e.d_squared += sum * sum;
    }
    out.push_back(e);
  }
  return out;
}

template <int Dim>
DoubleReferenceResult pitch(const SpaceMesh& mesh, std::vector<double> times, double end_time,
                            const std::vector<double>& bound) {
  const int nv = mesh.vertex_count();
  std::vector<std::vector<StarElement<Dim>>> stars(nv);
  for (int v = 0; v < nv; ++v) stars[v] = star_elements<Dim>(mesh, v);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> front;
  for (int v = 0; v < nv; ++v) {
    if (mesh.active(v) && times[v] < end_time) front.emplace(times[v], v);
  }
  DoubleReferenceResult result;
  while (!front.empty()) {
    const int v = front.top().second;
    front.pop();
    double apex = end_time;
    for (const StarElement<Dim>& e : stars[v]) {
      double s = bound[v];
      std::array<double, Dim> g0{};
      for (int i = 0; i < Dim; ++i) {
        for (int j = 0; j < Dim; ++j) g0[i] += e.inverse[i][j] * times[e.others[j]];
      }
      double b = 0.0, g0_squared = 0.0;
      for (int i = 0; i < Dim; ++i) {
        b += g0[i] * e.d[i];
        g0_squared += g0[i] * g0[i];
        s = std::min(s, bound[e.others[i]]);
      }
      // |g0 + t d|^2 = s^2 at the largest root.
      const double c = g0_squared - s * s;
      const double disc = b * b - e.d_squared * c;
      apex = disc < 0.0 ? times[v] : std::min(apex, (-b + std::sqrt(disc)) / e.d_squared);
    }
    if (!(apex > times[v])) return result;
    times[v] = apex;
    ++result.tents;
    result.simplices += static_cast<long>(stars[v].size());  // one per star element
    result.apex_sum += apex;
    if (apex < end_time) front.emplace(apex, v);
  }
  result.completed = true;
  return result;
}

}  // namespace

DoubleReferenceResult pitch_double_reference(const SpaceMesh& mesh,
                                             std::span<const double> initial_times,
                                             double start_time, double end_time,
                                             std::span<const Cone> cones) {
  const int nv = mesh.vertex_count();
  if (cones.size() != static_cast<std::size_t>(nv) ||
      (!initial_times.empty() && initial_times.size() != static_cast<std::size_t>(nv))) {
    throw std::invalid_argument("pitch_double_reference: one cone (and time) per vertex");
  }
  std::vector<double> bound(nv);
  for (int v = 0; v < nv; ++v) {
    if (!cones[v].isotropic) {
      throw std::invalid_argument("pitch_double_reference: isotropic cones only");
    }
    bound[v] = cones[v].slope / cones[v].speed;
  }
  std::vector<double> times(initial_times.begin(), initial_times.end());
  if (times.empty()) times.assign(nv, start_time);
  switch (mesh.dimension()) {
    case 1:
      return pitch<1>(mesh, std::move(times), end_time, bound);
    case 2:
      return pitch<2>(mesh, std::move(times), end_time, bound);
    case 3:
      return pitch<3>(mesh, std::move(times), end_time, bound);
    default:
      throw std::invalid_argument("pitch_double_reference: dimension 1, 2 or 3");
  }
}

}  // namespace tents
