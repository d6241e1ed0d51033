#include "tents/support/acute_meshes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <random>

namespace tents::support {

SpaceMeshData mesh_data(int dimension, const std::vector<double>& coordinates,
                        const std::vector<int>& simplices) {
  SpaceMeshData data;
  data.file = "generated";
  data.dimension = dimension;
  data.coordinates.reserve(coordinates.size());
  for (double x : coordinates) data.coordinates.push_back(to_rational(x));
  data.simplices = simplices;
  data.vertex_lines.assign(coordinates.size() / dimension, 0);
  data.simplex_lines.assign(simplices.size() / (dimension + 1), 0);
  return data;
}

SpaceMeshData interval(int cells, double length) {
  std::vector<double> x;
  std::vector<int> s;
  for (int i = 0; i <= cells; ++i) x.push_back(length * i / cells);
  for (int i = 0; i < cells; ++i) s.insert(s.end(), {i, i + 1});
  return mesh_data(1, x, s);
}

SpaceMeshData equilateral_patch(int nx, int ny, double h) {
  std::vector<double> x;
  std::vector<int> s;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      x.push_back(h * (i + 0.5 * j));
      x.push_back(h * j * std::sqrt(3.0) / 2.0);
    }
  }
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      s.insert(s.end(), {id(i, j), id(i + 1, j), id(i, j + 1)});
      s.insert(s.end(), {id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return mesh_data(2, x, s);
}

SpaceMeshData icosahedral_star() {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<std::array<double, 3>> v;
  for (double a : {-1.0, 1.0}) {
    for (double b : {-phi, phi}) {
      v.push_back({0, a, b});
      v.push_back({a, b, 0});
      v.push_back({b, 0, a});
    }
  }
  std::vector<double> x = {0, 0, 0};
  for (const auto& p : v) x.insert(x.end(), p.begin(), p.end());
  // The faces are the triples of mutually adjacent vertices (edge length 2).
  auto adjacent = [&](int i, int j) {
    double d2 = 0;
    for (int k = 0; k < 3; ++k) d2 += (v[i][k] - v[j][k]) * (v[i][k] - v[j][k]);
    return std::fabs(d2 - 4.0) < 1e-9;
  };
  std::vector<int> s;
  for (int i = 0; i < 12; ++i) {
    for (int j = i + 1; j < 12; ++j) {
      for (int k = j + 1; k < 12; ++k) {
        if (adjacent(i, j) && adjacent(j, k) && adjacent(i, k))
          s.insert(s.end(), {0, i + 1, j + 1, k + 1});
      }
    }
  }
  return mesh_data(3, x, s);
}

SpaceMeshData shuffled_fan(int count, unsigned seed) {
  constexpr double kPi = 3.14159265358979323846;
  std::mt19937 random(seed);
  std::vector<int> id(count + 1);
  std::iota(id.begin(), id.end(), 0);
  std::shuffle(id.begin(), id.end(), random);
  std::vector<double> x(2 * (count + 1));
  for (int k = 1; k <= count; ++k) {
    x[2 * id[k]] = std::cos(2 * kPi * (k - 1) / count);
    x[2 * id[k] + 1] = std::sin(2 * kPi * (k - 1) / count);
  }
  std::vector<int> order(count);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), random);
  std::vector<int> s;
  for (const int k : order) s.insert(s.end(), {id[0], id[1 + k], id[1 + (k + 1) % count]});
  return mesh_data(2, x, s);
}

}  // namespace tents::support
