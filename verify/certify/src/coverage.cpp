// Decision 6, coverage, and the checks that make the face table trustworthy: cracks (an
// interior face hiding as two boundary faces) and the winding of the simplices around every
// interior codimension-2 face. docs/certificate.md states the theorem these checks prove and
// its argument; the comments here say which step each check is.

#include <algorithm>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <numeric>
#include <string>

#include "fast_orientation.hpp"
#include "instantiate.hpp"
#include "internal.hpp"
#include "parallel.hpp"
#include "tents/number/error.hpp"
#include "tents/predicates/simplex_overlap.hpp"

namespace tents::verify::detail {
namespace {

template <class Input>
Rational exact(const Input& x) {
  return Rational(x);
}

// Pairs (i, j) of simplices whose bounding boxes overlap with positive measure and for which
// `keep(i, j)` holds, by a sweep along the first coordinate. Boxes are exact (Input
// comparisons). The sweep runs in parallel blocks; the pairs come in the serial sweep's order,
// each block's after its first `cap` only counted (in `more`): at most `cap` of them can
// be reported, and a hostile input's quadratic number of pairs is never stored.
struct Overlaps {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  long more = 0;
};
template <int Dim, class Input, class Keep>
Overlaps overlapping_boxes(const std::vector<SimplexPoints<Dim, Input>>& simplices,
                           const Keep& keep, long cap) {
  const std::size_t count = simplices.size();
  std::vector<std::array<Input, Dim>> lo(count), hi(count);
  parallel_chunks(count, [&](std::size_t first, std::size_t last) {
    for (std::size_t s = first; s < last; ++s) {
      lo[s] = hi[s] = simplices[s][0];
      for (int i = 1; i <= Dim; ++i) {
        for (int j = 0; j < Dim; ++j) {
          if (simplices[s][i][j] < lo[s][j]) lo[s][j] = simplices[s][i][j];
          if (hi[s][j] < simplices[s][i][j]) hi[s][j] = simplices[s][i][j];
        }
      }
    }
  });
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), 0);
  parallel_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return lo[a][0] < lo[b][0] || (!(lo[b][0] < lo[a][0]) && a < b);
  });
  constexpr std::size_t kBlock = 256;
  std::vector<Overlaps> found((count + kBlock - 1) / kBlock);
  parallel_blocks(count, kBlock, [&](std::size_t block, std::size_t first, std::size_t last) {
    Overlaps& mine = found[block];
    for (std::size_t a = first; a < last; ++a) {
      const std::size_t i = order[a];
      for (std::size_t b = a + 1; b < count && lo[order[b]][0] < hi[i][0]; ++b) {
        const std::size_t j = order[b];
        bool apart = false;
        for (int k = 1; k < Dim && !apart; ++k)
          apart = !(lo[j][k] < hi[i][k] && lo[i][k] < hi[j][k]);
        if (apart || !keep(i, j)) continue;
        if (static_cast<long>(mine.pairs.size()) < cap) {
          mine.pairs.emplace_back(i, j);
        } else {
          ++mine.more;
        }
      }
    }
  });
  Overlaps all;
  for (const Overlaps& block : found) {
    all.pairs.insert(all.pairs.end(), block.pairs.begin(), block.pairs.end());
    all.more += block.more;
  }
  return all;
}

bool all_doubles(const SpaceMeshData& mesh) {
  double d = 0.0;
  for (const Rational& x : mesh.coordinates) {
    if (!exactly_double(x, &d)) return false;
  }
  return true;
}

FaceKey sorted_key(const int* ids, int count) {
  FaceKey key{-1, -1, -1, -1};
  for (int i = 0; i < count; ++i) key[i] = ids[i];
  std::sort(key.begin(), key.begin() + count);
  return key;
}

// ---------------------------------------------------------------------------------------------
// The domain (--domain SPACE_MESH), validated here, independently of the kernel's SpaceMesh.

template <class Input>
struct Domain {
  int n = 0;
  std::vector<Input> coordinates;             // n per vertex
  std::vector<int> simplices;                 // n + 1 per simplex
  std::vector<Input> bottom;                  // the initial front: one time per vertex
  std::vector<int> star_begin, star;          // simplices around each vertex (CSR)
  std::vector<unsigned char> boundary_facet;  // (n + 1) per simplex: facet opposite i
  std::vector<int> component;                 // per simplex: facet-connected component
  int components = 0;
  std::vector<int> by_position;         // vertex ids sorted by coordinates
  std::vector<Rational> region_volume;  // per component: the prisms' volume

  const Input& coordinate(int v, int j) const {
    return coordinates[static_cast<std::size_t>(v) * n + j];
  }
  const int* simplex(int s) const {
    return simplices.data() + static_cast<std::size_t>(s) * (n + 1);
  }
  int simplex_count() const { return static_cast<int>(simplices.size()) / (n + 1); }
  int vertex_count() const { return static_cast<int>(coordinates.size()) / n; }

  // Lexicographic order of positions: a < the position of vertex b, and the reverse.
  bool position_less(const Input* a, int b) const {
    for (int j = 0; j < n; ++j) {
      if (a[j] < coordinate(b, j)) return true;
      if (coordinate(b, j) < a[j]) return false;
    }
    return false;
  }
  bool vertex_less(int b, const Input* a) const {
    for (int j = 0; j < n; ++j) {
      if (coordinate(b, j) < a[j]) return true;
      if (a[j] < coordinate(b, j)) return false;
    }
    return false;
  }
  // The vertex at exactly this position, or -1.
  int find(const Input* position) const {
    const auto it = std::lower_bound(by_position.begin(), by_position.end(), position,
                                     [&](int v, const Input* p) { return vertex_less(v, p); });
    return it != by_position.end() && same(position, *it) ? *it : -1;
  }
  bool same(const Input* a, int b) const {
    for (int j = 0; j < n; ++j) {
      if (!(a[j] == coordinate(b, j))) return false;
    }
    return true;
  }
};

template <class Input>
Input convert(const Rational& x, bool round) {
  if constexpr (std::is_same_v<Input, double>) {
    double d = 0.0;
    if (exactly_double(x, &d)) return d;
    if (round) return nearest_double(x);
    // certify.cpp chooses the rational path when a domain number is not a double.
    throw InputError("--domain", 0, "internal: a domain number is not a double");
  } else {
    (void)round;
    return x;
  }
}

template <int N, class Input>
Domain<Input> build_domain(const SpaceMeshData& mesh, const Input& flat_bottom, const Input& top,
                           bool round) {
  const std::string& file = mesh.file;
  if (mesh.dimension != N) {
    throw InputError(file, 0,
                     "the domain has dimension " + std::to_string(mesh.dimension) +
                         ", the space-time mesh space dimension " + std::to_string(N));
  }
  Domain<Input> d;
  d.n = N;
  const int vertices = static_cast<int>(mesh.vertex_count());
  const int simplices = static_cast<int>(mesh.simplex_count());
  if (simplices == 0) throw InputError(file, 0, "the domain has no simplices");
  if (mesh.coordinates.size() != static_cast<std::size_t>(vertices) * N ||
      mesh.simplices.size() != static_cast<std::size_t>(simplices) * (N + 1)) {
    throw InputError(file, 0, "the domain's coordinate or simplex arrays do not match the counts");
  }
  for (std::size_t i = 0; i < mesh.simplices.size(); ++i) {
    if (mesh.simplices[i] < 0 || mesh.simplices[i] >= vertices) {
      throw InputError(file, mesh.simplex_lines[i / (N + 1)],
                       "vertex id " + std::to_string(mesh.simplices[i]) + " out of range");
    }
  }
  for (const Rational& x : mesh.coordinates) d.coordinates.push_back(convert<Input>(x, round));
  d.simplices = mesh.simplices;
  const auto line = [&](int s) { return mesh.simplex_lines[static_cast<std::size_t>(s)]; };

  // The bottom of the slab: the domain's `times` (a non-flat initial front), checked to lie
  // strictly below the top so that the region's interior is connected over each component.
  if (mesh.times) {
    if (mesh.times->size() != static_cast<std::size_t>(vertices))
      throw InputError(file, 0, "the domain's times section does not match its vertices");
    for (int v = 0; v < vertices; ++v) {
      d.bottom.push_back(convert<Input>((*mesh.times)[v], round));
      if (!(d.bottom.back() < top)) {
        throw InputError(file, mesh.vertex_lines[v],
                         "the initial time of vertex " + std::to_string(v) +
                             " is not below the slab's top " + exact_text(exact(top)));
      }
    }
  }

  // Every simplex non-degenerate, oriented positively (swap two ids when negative).
  std::vector<SimplexPoints<N, Input>> points(simplices);
  for (int s = 0; s < simplices; ++s) {
    int* ids = d.simplices.data() + static_cast<std::size_t>(s) * (N + 1);
    SimplexPoints<N, Input> p;
    for (int i = 0; i <= N; ++i) {
      for (int j = 0; j < N; ++j) p[i][j] = d.coordinate(ids[i], j);
    }
    const int sign = orientation_sign<N>(p);
    if (sign == 0)
      throw InputError(file, line(s), "domain simplex " + std::to_string(s) + " is degenerate");
    if (sign < 0) {
      std::swap(ids[0], ids[1]);
      std::swap(p[0], p[1]);
    }
    points[s] = p;
  }

  // Facets: in one simplex (boundary) or two on opposite sides; union-find joins across.
  struct Facet {
    FaceKey key;
    int simplex, local;
    bool operator<(const Facet& o) const {
      return key != o.key ? key < o.key : simplex < o.simplex;
    }
  };
  std::vector<Facet> facets;
  facets.reserve(static_cast<std::size_t>(simplices) * (N + 1));
  for (int s = 0; s < simplices; ++s) {
    const int* ids = d.simplex(s);
    for (int skip = 0; skip <= N; ++skip) {
      int rest[3];
      for (int i = 0, j = 0; i <= N; ++i) {
        if (i != skip) rest[j++] = ids[i];
      }
      facets.push_back({sorted_key(rest, N), s, skip});
    }
  }
  std::sort(facets.begin(), facets.end());
  std::vector<int> parent(simplices);
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int s) {
    while (parent[s] != s) s = parent[s] = parent[parent[s]];
    return s;
  };
  d.boundary_facet.assign(static_cast<std::size_t>(simplices) * (N + 1), 0);
  for (std::size_t b = 0; b < facets.size();) {
    std::size_t e = b + 1;
    while (e < facets.size() && facets[e].key == facets[b].key) ++e;
    const Facet& f = facets[b];
    if (e - b == 1) {
      d.boundary_facet[static_cast<std::size_t>(f.simplex) * (N + 1) + f.local] = 1;
    } else if (e - b > 2) {
      throw InputError(file, line(f.simplex),
                       "a facet of domain simplex " + std::to_string(f.simplex) + " lies in " +
                           std::to_string(e - b) + " simplices");
    } else {
      const Facet& g = facets[b + 1];
      // Both simplices are positive: the opposite vertices are on opposite sides iff the
      // facet, read in each simplex's own order, has opposite orientations there; with the
      // positive orientation that is the same as the vertices lying on opposite sides.
      SimplexPoints<N, Input> p;
      int k = 0;
      for (int i = 0; i < N; ++i) {
        for (int j = 0; j < N; ++j) p[k][j] = d.coordinate(f.key[i], j);
        ++k;
      }
      const auto side = [&](const Facet& x) {
        const int v = d.simplex(x.simplex)[x.local];
        for (int j = 0; j < N; ++j) p[N][j] = d.coordinate(v, j);
        return orientation_sign<N>(p);
      };
      if (side(f) * side(g) >= 0) {
        throw InputError(file, line(g.simplex),
                         "domain simplices " + std::to_string(f.simplex) + " and " +
                             std::to_string(g.simplex) +
                             " share a facet but lie on the same side of it");
      }
      parent[root(f.simplex)] = root(g.simplex);
    }
    b = e;
  }

  // Embedded: no two simplices with overlapping interiors (pairs with overlapping boxes are
  // decided exactly; a shared facet or vertex separates neighbours at the first try).
  const auto overlapping = overlapping_boxes<N, Input>(
      points,
      [&](std::size_t i, std::size_t j) {
        return simplex_interiors_overlap<N, Input>(points[i], points[j]);
      },
      1);
  if (!overlapping.pairs.empty()) {
    const auto [i, j] = overlapping.pairs.front();
    throw InputError(file, line(static_cast<int>(j)),
                     "domain simplices " + std::to_string(i) + " and " + std::to_string(j) +
                         " overlap: the domain mesh is not embedded");
  }

  d.component.resize(simplices);
  std::vector<int> number(simplices, -1);
  for (int s = 0; s < simplices; ++s) {
    int& c = number[root(s)];
    if (c < 0) c = d.components++;
    d.component[s] = c;
  }

  // Stars and the position index.
  d.star_begin.assign(vertices + 1, 0);
  for (const int v : d.simplices) ++d.star_begin[v + 1];
  std::partial_sum(d.star_begin.begin(), d.star_begin.end(), d.star_begin.begin());
  d.star.resize(d.simplices.size());
  std::vector<int> fill(d.star_begin.begin(), d.star_begin.end() - 1);
  for (int s = 0; s < simplices; ++s) {
    for (int i = 0; i <= N; ++i) d.star[fill[d.simplex(s)[i]]++] = s;
  }
  d.by_position.resize(vertices);
  std::iota(d.by_position.begin(), d.by_position.end(), 0);
  std::sort(d.by_position.begin(), d.by_position.end(), [&](int a, int b) {
    return d.position_less(&d.coordinates[static_cast<std::size_t>(a) * N], b);
  });
  for (std::size_t i = 1; i < d.by_position.size(); ++i) {
    const int a = d.by_position[i - 1], b = d.by_position[i];
    if (d.same(&d.coordinates[static_cast<std::size_t>(a) * N], b) &&
        d.star_begin[a] != d.star_begin[a + 1] && d.star_begin[b] != d.star_begin[b + 1]) {
      throw InputError(file, mesh.vertex_lines[b],
                       "domain vertices " + std::to_string(a) + " and " + std::to_string(b) +
                           " are the same point");
    }
  }

  // The region over each component: sum over its simplices of |sigma| (top - mean bottom).
  d.region_volume.assign(d.components, Rational(0));
  Rational factorial(1);
  for (int i = 2; i <= N; ++i) factorial *= i;
  for (int s = 0; s < simplices; ++s) {
    Matrix<Rational, N> rows;
    const int* ids = d.simplex(s);
    Rational mean_bottom(0);
    for (int i = 0; i < N; ++i) {
      for (int j = 0; j < N; ++j)
        rows[i][j] = exact(d.coordinate(ids[i + 1], j)) - exact(d.coordinate(ids[0], j));
    }
    for (int i = 0; i <= N; ++i)
      mean_bottom += exact(d.bottom.empty() ? flat_bottom : d.bottom[ids[i]]);
    mean_bottom /= N + 1;
    const Rational base = determinant<Rational, N>(rows) / factorial;  // positive
    d.region_volume[d.component[s]] += base * (exact(top) - mean_bottom);
  }
  return d;
}

// ---------------------------------------------------------------------------------------------

template <int N, class Input>
class CoverageCheck {
 public:
  CoverageCheck(const Work<Input>& work, const FaceTable& table, const CertifyOptions& options,
                Certificate& out)
      : work_(work), table_(table), options_(options), out_(out) {}

  void report(const std::string& kind, long simplex, long other, std::vector<long> vertices,
              std::string value) {
    long& count = reported_[kind];
    if (count++ < options_.max_reported)
      out_.violations.push_back({kind, simplex, other, std::move(vertices), std::move(value)});
  }

  std::vector<long> face_vertices(const FaceKey& key) const {
    return std::vector<long>(key.begin(), key.begin() + N + 1);
  }

  // Cracks: boundary faces in one hyperplane whose relative interiors overlap. A hanging
  // node, a point under two ids (welding off) or overlapping simplices all leave such a pair;
  // without this check the interior face between them would never be judged.
  void find_cracks() {
    constexpr int D = N + 1;
    const std::size_t count = table_.boundary_faces.size();
    // A face whose vertices share coordinate k lies in the plane x_k = c: its normal is e_k
    // (every other cofactor has the zero column k) when the face is not degenerate, i.e.
    // when its projection without coordinate k is not. The flat bottom and top and the
    // sides of a box are such faces: no rational arithmetic, and they sort by (k, c).
    // axis[f]: k, or -1 (another plane), or -2 (degenerate in a plane x_k = c).
    std::vector<signed char> axis(count, -1);
    const FilterStats counted = filter_stats();  // the plane tests are not decisions
    parallel_chunks(count, [&](std::size_t first, std::size_t last) {
      for (std::size_t f = first; f < last; ++f) {
        const FaceKey& key = table_.boundary_faces[f].key;
        for (int k = 0; k < D; ++k) {
          bool shared = true;
          for (int i = 1; i <= N && shared; ++i)
            shared = work_.coordinate(key[i], k) == work_.coordinate(key[0], k);
          if (!shared) continue;
          SimplexPoints<N, Input> projected;
          for (int i = 0; i <= N; ++i) {
            for (int j = 0, c = 0; j < D; ++j) {
              if (j != k) projected[i][c++] = work_.coordinate(key[i], j);
            }
          }
          axis[f] = static_cast<signed char>(orientation_sign<N>(projected) != 0 ? k : -2);
          break;
        }
      }
    });
    filter_stats() = counted;
    struct Flat {
      int axis;
      int face;
    };
    struct Entry {
      std::array<Rational, D + 1> plane;  // normal (first non-zero entry 1) and offset
      int face;
    };
    std::vector<Flat> flats;
    std::vector<Entry> entries;
    for (std::size_t f = 0; f < count; ++f) {
      if (axis[f] >= 0) flats.push_back({axis[f], static_cast<int>(f)});
      if (axis[f] == -1) entries.push_back({{}, static_cast<int>(f)});
    }
    const auto offset = [&](const Flat& a) -> const Input& {
      return work_.coordinate(table_.boundary_faces[a.face].key[0], a.axis);
    };
    // The order of the planes (e_k, c) as rational tuples: larger k first (e_k has its 1
    // where e_m, m > k, has 0), then c; ties by face.
    parallel_sort(flats.begin(), flats.end(), [&](const Flat& a, const Flat& b) {
      if (a.axis != b.axis) return a.axis > b.axis;
      if (offset(a) < offset(b)) return true;
      if (offset(b) < offset(a)) return false;
      return a.face < b.face;
    });
    parallel_chunks(
        entries.size(),
        [&](std::size_t first, std::size_t last) {
          for (std::size_t i = first; i < last; ++i) {
            Entry& e = entries[i];
            const FaceKey& key = table_.boundary_faces[e.face].key;
            std::array<Rational, D> origin;
            for (int j = 0; j < D; ++j) origin[j] = exact(work_.coordinate(key[0], j));
            // Normal component k: the cofactor of column k in the matrix of edge vectors.
            for (int k = 0; k < D; ++k) {
              Matrix<Rational, D - 1> minor;
              for (int r = 1; r <= N; ++r) {
                for (int j = 0, c = 0; j < D; ++j) {
                  if (j != k) minor[r - 1][c++] = exact(work_.coordinate(key[r], j)) - origin[j];
                }
              }
              e.plane[k] = (k % 2 == 0 ? 1 : -1) * determinant<Rational, D - 1>(minor);
            }
            int lead = 0;
            while (lead < D && e.plane[lead].is_zero()) ++lead;
            if (lead == D) {  // degenerate face: its simplex has zero volume, reported
              e.face = -1;
              continue;
            }
            const Rational scale = e.plane[lead];
            e.plane[D] = 0;
            for (int k = 0; k < D; ++k) {
              e.plane[k] /= scale;
              e.plane[D] += e.plane[k] * origin[k];
            }
          }
        },
        64);
    entries.erase(
        std::remove_if(entries.begin(), entries.end(), [](const Entry& e) { return e.face < 0; }),
        entries.end());
    parallel_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
      return a.plane < b.plane || (a.plane == b.plane && a.face < b.face);
    });
    // The groups of both lists, merged in plane order.
    const auto flat_plane = [&](const Flat& a) {
      std::array<Rational, D + 1> plane;
      for (int k = 0; k < D; ++k) plane[k] = Rational(k == a.axis ? 1 : 0);
      plane[D] = exact(offset(a));
      return plane;
    };
    std::size_t fb = 0, eb = 0;
    std::vector<int> faces;
    while (fb < flats.size() || eb < entries.size()) {
      // (Each group's end is found only when it is taken: scanning the other list's group on
      // every step would be quadratic in the number of groups.)
      const bool flat_first =
          eb == entries.size() || (fb < flats.size() && flat_plane(flats[fb]) < entries[eb].plane);
      faces.clear();
      int drop = 0;  // a coordinate the hyperplane is not parallel to: projection is injective
      if (flat_first) {
        std::size_t fe = fb;
        while (fe < flats.size() && flats[fe].axis == flats[fb].axis &&
               !(offset(flats[fb]) < offset(flats[fe])))
          faces.push_back(flats[fe++].face);
        drop = flats[fb].axis;
        fb = fe;
      } else {
        std::size_t ee = eb;
        while (ee < entries.size() && entries[ee].plane == entries[eb].plane)
          faces.push_back(entries[ee++].face);
        while (entries[eb].plane[drop].is_zero()) ++drop;
        eb = ee;
      }
      if (faces.size() > 1) crack_group(faces, drop);
    }
  }

  void crack_group(const std::vector<int>& faces, int drop) {
    constexpr int D = N + 1;
    std::vector<SimplexPoints<N, Input>> projected(faces.size());
    for (std::size_t i = 0; i < faces.size(); ++i) {
      const FaceKey& key = table_.boundary_faces[faces[i]].key;
      for (int v = 0; v <= N; ++v) {
        for (int j = 0, c = 0; j < D; ++j) {
          if (j != drop) projected[i][v][c++] = work_.coordinate(key[v], j);
        }
      }
    }
    const auto overlapping = overlapping_boxes<N, Input>(
        projected,
        [&](std::size_t i, std::size_t j) {
          return simplex_interiors_overlap<N, Input>(projected[i], projected[j]);
        },
        options_.max_reported);
    out_.cracked_faces += overlapping.more;  // beyond max_reported: counted, not reported
    for (const auto& [i, j] : overlapping.pairs) {
      const BoundaryFace& a = table_.boundary_faces[faces[i]];
      const BoundaryFace& b = table_.boundary_faces[faces[j]];
      ++out_.cracked_faces;
      report("crack", a.simplex, b.simplex, face_vertices(a.key),
             "boundary faces overlap: an interior face split by a hanging node or repeated "
             "point, or overlapping simplices (other face: vertices " +
                 ids_text(b.key) + ")");
    }
  }

  std::string ids_text(const FaceKey& key) const {
    std::string s;
    for (int i = 0; i <= N; ++i) s += (i ? " " : "") + std::to_string(key[i]);
    return s;
  }

  // The simplices around every interior codimension-2 face E must wind around it exactly
  // once. In the plane normal to E each simplex is a wedge between the rays to its two other
  // vertices; the number of wedges containing one direction u (just past the ray to a
  // vertex A of the first wedge, into that wedge) is the number of sheets near E. Every
  // test is an orientation sign of E, two points (the 2D cross product in that plane).
  void check_winding(const std::vector<signed char>& orientation) {
    constexpr int D = N + 1;
    struct Record {
      // The key packed into two words (as the face table's), so that sorting compares
      // integers: the same order as the key's (ids >= 0; unused entries -1, in every key).
      std::uint64_t high, low;
      int simplex, p, q;  // rays ordered so that orient(E, p, q) > 0
      FaceKey key() const {
        const auto id = [](std::uint64_t word) {
          return static_cast<int>(static_cast<std::uint32_t>(word));
        };
        return {id(high >> 32), id(high), id(low >> 32), id(low)};
      }
      bool operator<(const Record& o) const {
        return high != o.high ? high < o.high : low != o.low ? low < o.low : simplex < o.simplex;
      }
      bool same_key(const Record& o) const { return high == o.high && low == o.low; }
    };
    // Records grouped by the smallest vertex of their key (lowest_vertex_lists): vertex by
    // vertex, in increasing order, the same sequence as one sort of all records.
    const VertexLists lists =
        lowest_vertex_lists(work_.simplices(), N, work_.vertex_count(), 3, &orientation);
    // Vertices in parallel chunks; the faces not wound once are reported afterwards in key
    // order (the serial order), so the report does not depend on the schedule.
    struct Failure {
      FaceKey key;
      int simplex;
      long sheets;
      bool operator<(const Failure& o) const { return key < o.key; }
    };
    std::vector<Failure> failures;
    std::mutex failures_mutex;
    parallel_chunks(
        static_cast<std::size_t>(work_.vertex_count()), [&](std::size_t first, std::size_t last) {
          std::vector<Record> records;
          std::vector<int> rays;
          std::vector<Failure> found;
          for (long v = static_cast<long>(first); v < static_cast<long>(last); ++v) {
            records.clear();
            for (long at = lists.begin[v]; at < lists.begin[v + 1]; ++at) {
              const long s = lists.simplex[at];
              const int* ids = work_.simplices().data() + s * (D + 1);
              // The corners by id (distinct: the simplex has a non-zero volume); v is the
              // one of rank `rank`, and the faces under v exclude every corner below it.
              std::array<int, D + 1> by_id{};  // local indices in increasing id order
              for (int l = 0; l <= D; ++l) {
                int b = l;
                for (; b > 0 && ids[by_id[b - 1]] > ids[l]; --b) by_id[b] = by_id[b - 1];
                by_id[b] = l;
              }
              int rank = 0;
              while (ids[by_id[rank]] != v) ++rank;
              for (int x = 0; x <= D; ++x) {
                for (int y = x + 1; y <= D; ++y) {
                  // Excluding ranks x and y keeps E = the other ranks; it starts with v iff
                  // its smallest rank is `rank`.
                  const int smallest = x > 0 ? 0 : (y > 1 ? 1 : 2);
                  if (smallest != rank) continue;
                  // The permutation (E in id order, i, j) of the simplex's local order, with
                  // i < j the excluded corners' local indices.
                  const int i = std::min(by_id[x], by_id[y]), j = std::max(by_id[x], by_id[y]);
                  std::array<int, D + 1> perm{};
                  int k = 0;
                  for (int l = 0; l <= D; ++l) {
                    if (l != x && l != y) perm[k++] = by_id[l];
                  }
                  perm[k] = i;
                  perm[k + 1] = j;
                  int inversions = 0;
                  for (int c = 0; c <= D; ++c) {
                    for (int d = c + 1; d <= D; ++d) inversions += perm[c] > perm[d] ? 1 : 0;
                  }
                  const int sign = orientation[s] * (inversions % 2 == 0 ? 1 : -1);
                  Record r;
                  FaceKey key{-1, -1, -1, -1};
                  for (int l = 0; l < k; ++l) key[l] = ids[perm[l]];
                  const auto word = [](int first, int second) {
                    return (std::uint64_t{static_cast<std::uint32_t>(first)} << 32) |
                           static_cast<std::uint32_t>(second);
                  };
                  r.high = word(key[0], key[1]);
                  r.low = word(key[2], key[3]);
                  r.simplex = static_cast<int>(s);
                  r.p = sign > 0 ? ids[i] : ids[j];
                  r.q = sign > 0 ? ids[j] : ids[i];
                  records.push_back(r);
                }
              }
            }
            std::sort(records.begin(), records.end());
            for (std::size_t b = 0; b < records.size();) {
              std::size_t e = b + 1;
              while (e < records.size() && records[e].same_key(records[b])) ++e;
              // Interior iff every face E + ray lies in exactly two simplices of the group.
              rays.clear();
              for (std::size_t r = b; r < e; ++r) {
                rays.push_back(records[r].p);
                rays.push_back(records[r].q);
              }
              std::sort(rays.begin(), rays.end());
              bool interior = true;
              for (std::size_t r = 0; r < rays.size() && interior; r += 2) {
                interior = r + 1 < rays.size() && rays[r] == rays[r + 1] &&
                           (r + 2 >= rays.size() || rays[r + 2] != rays[r]);
              }
              if (interior) {
                const long sheets = wind(records, b, e);
                if (sheets != 1) found.push_back({records[b].key(), records[b].simplex, sheets});
              }
              b = e;
            }
          }
          if (found.empty()) return;
          const std::lock_guard<std::mutex> lock(failures_mutex);
          failures.insert(failures.end(), found.begin(), found.end());
        });
    std::sort(failures.begin(), failures.end());
    for (const Failure& f : failures) {
      ++out_.winding_faces;
      report("winding", f.simplex, -1, std::vector<long>(f.key.begin(), f.key.begin() + N),
             "the simplices around this codimension-2 face cover it " + std::to_string(f.sheets) +
                 " times");
    }
  }

  // The number of sheets of the simplices around the records' face (1 when wound once).
  // Reads only the mesh: safe on any thread.
  template <class Records>
  long wind(const Records& records, std::size_t begin, std::size_t end) const {
    constexpr int D = N + 1;
    const FaceKey key = records[begin].key();
    const int a = records[begin].p;
    std::array<int, D + 1> ids{};
    for (int i = 0; i < N; ++i) ids[i] = key[i];
    const auto orient = [&](int x, int y) {
      ids[N] = x;
      ids[N + 1] = y;
      // Points sharing one coordinate exactly (a flat front or top, a vertical plane) give a
      // zero column: zero without arithmetic, where the filter could only fall back to exact.
      for (int j = 0; j < D; ++j) {
        bool shared = true;
        for (int i = 1; i <= D && shared; ++i)
          shared = work_.coordinate(ids[i], j) == work_.coordinate(ids[0], j);
        if (shared) return 0;
      }
      return orientation_by_ids<D>(work_, ids);
    };
    // Every ray of an interior E lies in two records: its sign against a is computed once.
    // (Plain arrays, not initialised: clearing 64 pairs per face cost more than the look-ups.)
    constexpr std::size_t kKnown = 64;
    int known_ray[kKnown];
    int known_sign[kKnown];
    std::size_t known_count = 0;
    const auto side = [&](int x) {
      for (std::size_t i = 0; i < known_count; ++i) {
        if (known_ray[i] == x) return known_sign[i];
      }
      const int c = orient(x, a);
      if (known_count < kKnown) {
        known_ray[known_count] = x;
        known_sign[known_count++] = c;
      }
      return c;
    };
    // The wedges at a already know their other ray's side: orient(E, p, q) > 0 by the
    // records' order (decision 1's exact signs), so side(q) = -1 when p = a and side(p) = +1
    // when q = a.
    for (std::size_t r = begin; r < end && known_count + 1 < kKnown; ++r) {
      if (records[r].p == a && records[r].q != a) {
        known_ray[known_count] = records[r].q;
        known_sign[known_count++] = -1;
      } else if (records[r].q == a && records[r].p != a) {
        known_ray[known_count] = records[r].p;
        known_sign[known_count++] = 1;
      }
    }
    long sheets = 0;
    for (std::size_t r = begin; r < end; ++r) {
      const int p = records[r].p, q = records[r].q;
      // sign of cross(p, u), u just counter-clockwise of the ray to a.
      int cp;
      if (p == a) {
        cp = 1;
      } else if (const int c = side(p); c != 0) {
        cp = c;
      } else {
        cp = side(q) < 0 ? 1 : -1;  // p along a (same side of q as a) or opposite
      }
      if (cp <= 0) continue;
      int cq;
      if (q == a) {
        cq = -1;
      } else if (const int c = side(q); c != 0) {
        cq = -c;
      } else {
        cq = side(p) > 0 ? -1 : 1;
      }
      if (cq > 0) ++sheets;
    }
    return sheets;
  }

  // The slab's extent: --t0 / --t1, the domain's times for the bottom, or the extreme times.
  void slab_bounds() {
    bool first = true;
    for (const int v : work_.simplices()) {
      const Input& t = work_.coordinate(v, N);
      if (first || t < lo_) lo_ = t;
      if (first || hi_ < t) hi_ = t;
      first = false;
    }
    if (options_.t0) lo_ = convert<Input>(*options_.t0, options_.numbers_as_doubles);
    if (options_.t1) hi_ = convert<Input>(*options_.t1, options_.numbers_as_doubles);
    out_.t0 = exact(lo_);
    out_.t1 = exact(hi_);
  }

  // With --domain: every boundary face on the bottom (the initial front over one domain
  // simplex), the top (over one domain simplex) or the lateral boundary (over a boundary facet),
  // with its simplex on the region's side; every component of the domain with a bottom face.
  // Simplices may span several domain simplices (the 1D split does); only boundary faces need
  // their vertices over domain vertices.
  void against_domain() {
    const Domain<Input> domain =
        build_domain<N, Input>(*options_.domain, lo_, hi_, options_.numbers_as_doubles);
    out_.domain_components = domain.components;
    const long vertices = work_.vertex_count();
    std::vector<int> space(vertices, -2);  // -2: not looked up yet, -1: over no domain vertex
    const auto space_vertex = [&](int v) {
      if (space[v] == -2) {
        std::array<Input, N> position;
        for (int j = 0; j < N; ++j) position[j] = work_.coordinate(v, j);
        space[v] = domain.find(position.data());
      }
      return space[v];
    };
    const auto bottom = [&](int sv) -> const Input& {
      return domain.bottom.empty() ? lo_ : domain.bottom[sv];
    };
    std::vector<unsigned char> has_bottom(domain.components, 0);
    long unlocated = 0;
    for (const BoundaryFace& f : table_.boundary_faces) {
      std::array<int, N + 1> sv{};
      bool located = true;
      for (int i = 0; i <= N && located; ++i) located = (sv[i] = space_vertex(f.key[i])) >= 0;
      if (!located) {
        ++unlocated;
        classify(f, Place::elsewhere);
        continue;
      }
      bool on_bottom = true, on_top = true, in_slab = true;
      for (int i = 0; i <= N; ++i) {
        const Input& t = work_.coordinate(f.key[i], N);
        on_bottom = on_bottom && t == bottom(sv[i]);
        on_top = on_top && t == hi_;
        in_slab = in_slab && !(t < bottom(sv[i])) && !(hi_ < t);
      }
      // A domain simplex holding every vertex of the face, and one of its boundary facets
      // holding them too (for a lateral face).
      int holder = -1, facet = -1;
      for (int k = domain.star_begin[sv[0]]; k < domain.star_begin[sv[0] + 1] && facet < 0; ++k) {
        const int* tri = domain.simplex(domain.star[k]);
        bool all = true;
        for (int i = 1; i <= N && all; ++i) all = std::find(tri, tri + N + 1, sv[i]) != tri + N + 1;
        if (!all) continue;
        holder = domain.star[k];
        for (int i = 0; i <= N && facet < 0; ++i) {
          if (domain.boundary_facet[static_cast<std::size_t>(holder) * (N + 1) + i] &&
              std::find(sv.begin(), sv.end(), tri[i]) == sv.end()) {
            facet = i;
          }
        }
      }
      Place place = Place::elsewhere;
      if (holder >= 0 && on_bottom && side_of_face(f) > 0) {
        place = Place::bottom;
        has_bottom[domain.component[holder]] = 1;
      } else if (holder >= 0 && on_top && side_of_face(f) < 0) {
        place = Place::top;
      } else if (facet >= 0 && in_slab) {
        // The simplex must lie on the domain's side of the facet.
        const int* tri = domain.simplex(holder);
        SimplexPoints<N, Input> p;
        for (int i = 0; i <= N; ++i) {
          for (int j = 0; j < N; ++j) p[i][j] = domain.coordinate(tri[i], j);
        }
        const int q = opposite(f);
        for (int j = 0; j < N; ++j) p[facet][j] = work_.coordinate(q, j);
        if (orientation_sign<N>(p) > 0) place = Place::lateral;
      }
      classify(f, place);
    }
    if (unlocated > 0 && !options_.numbers_as_doubles && !all_doubles(*options_.domain)) {
      // The common trap: tents pitch rounds a domain's decimals to doubles, and exact
      // comparison then finds the slab's points over none of the domain's vertices.
      report("domain-rounding", -1, -1, {},
             std::to_string(unlocated) +
                 " boundary faces have a vertex over no domain vertex, and the domain's "
                 "coordinates are not all doubles: tents pitch used their nearest doubles; "
                 "certify with --numbers double to compare with those");
    }
    for (int c = 0; c < domain.components; ++c) {
      if (!has_bottom[c]) {
        report("volume-mismatch", -1, -1, {},
               "domain component " + std::to_string(c) + " has no bottom face above it");
        missing_bottom_ = true;
      }
    }
    region_ = Rational(0);
    for (const Rational& v : domain.region_volume) region_ += v;
  }

  int opposite(const BoundaryFace& f) const {
    return work_.simplices()[static_cast<std::size_t>(f.simplex) * (N + 2) + f.local];
  }

  // +1 when the face's simplex lies above the face (larger t on the vertical), -1 below, 0
  // for a vertical face. side(q) = orient(f_0..f_n, q) in key order; the point f_0 + e_t has
  // side = the n x n orientation of the projected face (expand along the last row), so no
  // inexact point is formed.
  int side_of_face(const BoundaryFace& f) const {
    constexpr int D = N + 1;
    SimplexPoints<D, Input> points;
    SimplexPoints<N, Input> projected;
    for (int i = 0; i <= N; ++i) {
      for (int j = 0; j < D; ++j) points[i][j] = work_.coordinate(f.key[i], j);
      for (int j = 0; j < N; ++j) projected[i][j] = work_.coordinate(f.key[i], j);
    }
    const int q = opposite(f);
    for (int j = 0; j < D; ++j) points[D][j] = work_.coordinate(q, j);
    return orientation_sign<D>(points) * orientation_sign<N>(projected);
  }

  // With --domain-volume only: the slab R^n x [t0, t1]; every vertex inside it, bottom and
  // top faces with their simplex on the slab's side, lateral faces vertical.
  void against_slab() {
    const long simplices = work_.simplex_count();
    std::vector<unsigned char> outside(simplices, 0);
    for (long s = 0; s < simplices; ++s) {
      const int* ids = work_.simplices().data() + s * (N + 2);
      for (int i = 0; i < N + 2; ++i) {
        const Input& t = work_.coordinate(ids[i], N);
        if (t < lo_ || hi_ < t) {
          ++out_.outside_domain;
          report("outside-domain", s, -1, std::vector<long>(ids, ids + N + 2),
                 "a vertex lies outside the slab [t0, t1]");
          outside[s] = 1;
          break;
        }
      }
    }
    for (const BoundaryFace& f : table_.boundary_faces) {
      if (outside[f.simplex]) continue;
      bool on_bottom = true, on_top = true;
      for (int i = 0; i <= N; ++i) {
        const Input& t = work_.coordinate(f.key[i], N);
        on_bottom = on_bottom && t == lo_;
        on_top = on_top && t == hi_;
      }
      const int side = side_of_face(f);
      classify(f, on_bottom && side > 0 ? Place::bottom
                  : on_top && side < 0  ? Place::top
                  : side == 0           ? Place::lateral
                                        : Place::elsewhere);
    }
    region_ = *options_.domain_volume * (exact(hi_) - exact(lo_));
  }

  enum class Place { bottom, top, lateral, elsewhere };

  void classify(const BoundaryFace& f, Place place) {
    switch (place) {
      case Place::bottom:
        ++out_.bottom_faces;
        break;
      case Place::top:
        ++out_.top_faces;
        break;
      case Place::lateral:
        ++out_.lateral_faces;
        break;
      case Place::elsewhere:
        ++out_.open_boundary_faces;
        report("open-boundary", f.simplex, -1, face_vertices(f.key),
               "a boundary face that is not on the slab's bottom, top or lateral boundary with "
               "its simplex inside (a hole, a crack or a simplex outside the region)");
        break;
    }
  }

  // The exact total volume against the region's.
  void compare_volumes() {
    bool ok = out_.open_boundary_faces == 0 && out_.outside_domain == 0 &&
              out_.cracked_faces == 0 && !missing_bottom_ && out_.simplices > 0;
    out_.volume_ok = out_.total_volume == region_;
    if (!*out_.volume_ok) {
      ok = false;
      report("volume-mismatch", -1, -1, {},
             "total " + exact_text(out_.total_volume) + ", expected " + exact_text(region_));
    }
    if (!(lo_ < hi_)) {
      ok = false;
      report("volume-mismatch", -1, -1, {}, "the slab is empty (t0 >= t1)");
    }
    out_.coverage_ok = ok;
  }

 private:
  const Work<Input>& work_;
  const FaceTable& table_;
  const CertifyOptions& options_;
  Certificate& out_;
  std::map<std::string, long> reported_;
  Input lo_{}, hi_{};
  Rational region_;
  bool missing_bottom_ = false;
};

}  // namespace

template <int N, class Input>
void check_coverage(const Work<Input>& work, const FaceTable& table,
                    const std::vector<signed char>& orientation, const CertifyOptions& options,
                    Certificate& out) {
  CoverageCheck<N, Input> check(work, table, options, out);
  check.find_cracks();
  check.check_winding(orientation);
  check.slab_bounds();
  if (options.domain) {
    out.coverage = "domain";
    check.against_domain();
    check.compare_volumes();
  } else if (options.domain_volume) {
    out.coverage = "domain-volume";
    check.against_slab();
    check.compare_volumes();
  } else {
    out.coverage = "not asked";
  }
}

#define TENTS_INSTANTIATE(N, T)                                                              \
  template void check_coverage<N, T>(const Work<T>&, const FaceTable&,                       \
                                     const std::vector<signed char>&, const CertifyOptions&, \
                                     Certificate&);
TENTS_FOR_EACH_DIMENSION_AND_INPUT(TENTS_INSTANTIATE)
#undef TENTS_INSTANTIATE

}  // namespace tents::verify::detail
