// The face table: every simplex lists its n + 2 faces (n + 1 vertex ids each) as sorted
// tuples; sorting the (key, simplex, local index) records puts copies of a face next to each
// other, and one scan counts them. No hash map, no per-face allocation.
//
// A face's key starts with its smallest vertex, so the faces are gathered vertex by vertex:
// each simplex is listed under the two smallest of its vertices (the only ones that start
// one of its faces), and the records of one vertex are sorted on their own. Visiting the
// vertices in increasing order yields exactly the order of one global sort, with a few dozen
// records in flight per vertex instead of (n + 2) per simplex. Blocks of vertices run in
// parallel and are joined in block order, so the table is the serial one on any schedule.

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <numeric>
#include <string>

#include "huge_pages.hpp"
#include "internal.hpp"
#include "parallel.hpp"

namespace tents::verify::detail {
namespace {

// The key packed into two words, so that sorting compares two integers instead of four
// (ids are non-negative ints; unused entries -1 become 0xffffffff, the same in every key).
struct FaceRecord {
  std::uint64_t high, low;
  int simplex;
  int local;  // index in the simplex of the vertex opposite the face
  bool operator<(const FaceRecord& o) const {
    return high != o.high ? high < o.high : low != o.low ? low < o.low : simplex < o.simplex;
  }
  bool same_face(const FaceRecord& o) const { return high == o.high && low == o.low; }
  FaceKey key() const {
    const auto id = [](std::uint64_t word) {
      return static_cast<int>(static_cast<std::uint32_t>(word));
    };
    return {id(high >> 32), id(high), id(low >> 32), id(low)};
  }
};

FaceRecord pack(const FaceKey& key, int simplex, int local) {
  const auto word = [](int a, int b) {
    return (std::uint64_t{static_cast<std::uint32_t>(a)} << 32) | static_cast<std::uint32_t>(b);
  };
  return {word(key[0], key[1]), word(key[2], key[3]), simplex, local};
}

// The simplex's (vertex id, local index) pairs in increasing order; false when it names a
// vertex twice (welding can do that): it has no n-faces, and its zero volume is already a
// violation.
bool sorted_corners(const int* ids, int width, std::array<std::pair<int, int>, 5>& sorted) {
  for (int i = 0; i < width; ++i) sorted[i] = {ids[i], i};
  for (int i = 1; i < width; ++i) {  // insertion sort: at most five entries
    for (int j = i; j > 0 && sorted[j] < sorted[j - 1]; --j) std::swap(sorted[j], sorted[j - 1]);
  }
  for (int i = 1; i < width; ++i) {
    if (sorted[i].first == sorted[i - 1].first) return false;
  }
  return true;
}

}  // namespace

VertexLists lowest_vertex_lists(const std::vector<int>& simplices, int n, long vertex_count,
                                int depth, const std::vector<signed char>* orientation) {
  const int width = n + 2;
  const std::size_t count = simplices.size() / static_cast<std::size_t>(width);
  VertexLists lists;
  assign_huge(lists.begin, static_cast<std::size_t>(vertex_count) + 1, 0L);
  const auto listed = [&](std::size_t s, std::array<std::pair<int, int>, 5>& sorted) {
    return (!orientation || (*orientation)[s] != 0) &&
           sorted_corners(simplices.data() + s * width, width, sorted);
  };
  // Counted and filled in parallel: atomic slots, so the order within a list is the
  // schedule's. Each user sorts what it makes of a list by (key, simplex), a total order.
  const auto each_listed_corner = [&](const auto& visit) {
    parallel_chunks(
        count,
        [&](std::size_t first, std::size_t last) {
          std::array<std::pair<int, int>, 5> sorted{};
          for (std::size_t s = first; s < last; ++s) {
            if (!listed(s, sorted)) continue;
            for (int i = 0; i < depth; ++i) visit(s, sorted[i].first);
          }
        },
        1 << 14);
  };
  each_listed_corner([&](std::size_t, int vertex) {
    std::atomic_ref<long>(lists.begin[static_cast<std::size_t>(vertex) + 1])
        .fetch_add(1, std::memory_order_relaxed);
  });
  std::partial_sum(lists.begin.begin(), lists.begin.end(), lists.begin.begin());
  assign_huge(lists.simplex, static_cast<std::size_t>(lists.begin.back()), 0);
  std::vector<long> fill(lists.begin.begin(), lists.begin.end() - 1);
  each_listed_corner([&](std::size_t s, int vertex) {
    const long at = std::atomic_ref<long>(fill[vertex]).fetch_add(1, std::memory_order_relaxed);
    lists.simplex[at] = static_cast<int>(s);
  });
  return lists;
}

FaceKey FaceTable::key(std::size_t f) const {
  const int width = n + 2;
  const int* ids = simplices->data() + static_cast<std::size_t>(interior[f].simplex[0]) * width;
  FaceKey key{-1, -1, -1, -1};
  for (int i = 0, j = 0; i < width; ++i) {
    if (i != interior[f].local[0]) key[j++] = ids[i];
  }
  for (int i = 1; i <= n; ++i) {  // insertion sort: at most four entries
    for (int j = i; j > 0 && key[j] < key[j - 1]; --j) std::swap(key[j], key[j - 1]);
  }
  return key;
}

namespace {

// What one block of vertices contributes, joined in block order.
struct FaceBlock {
  std::vector<SharedFace> interior;
  std::vector<BoundaryFace> boundary;
  struct Crowded {  // a face in more than two simplices
    FaceKey key;
    int first, second;
    std::size_t simplices;
  };
  std::vector<Crowded> crowded;
};

// The faces whose smallest vertex is in [first, last), in key order.
void gather_faces(const std::vector<int>& simplices, int n, const VertexLists& lists, long first,
                  long last, std::vector<FaceRecord>& records, FaceBlock& out) {
  const int width = n + 2;
  std::array<std::pair<int, int>, 5> sorted{};
  for (long v = first; v < last; ++v) {
    records.clear();
    for (long i = lists.begin[v]; i < lists.begin[v + 1]; ++i) {
      const int s = lists.simplex[i];
      sorted_corners(simplices.data() + static_cast<long>(s) * width, width, sorted);
      // The face without sorted[skip] starts with v iff its smallest remaining vertex is v.
      for (int skip = 0; skip < width; ++skip) {
        if (sorted[skip == 0 ? 1 : 0].first != v) continue;
        FaceKey key{-1, -1, -1, -1};
        for (int k = 0, j = 0; k < width; ++k) {
          if (k != skip) key[j++] = sorted[k].first;
        }
        records.push_back(pack(key, s, sorted[skip].second));
      }
    }
    std::sort(records.begin(), records.end());
    for (std::size_t b = 0; b < records.size();) {
      std::size_t e = b + 1;
      while (e < records.size() && records[e].same_face(records[b])) ++e;
      const FaceRecord& a = records[b];
      if (e - b == 1) {
        out.boundary.push_back({a.key(), a.simplex, a.local});
      } else if (e - b == 2) {
        const FaceRecord& c = records[b + 1];
        out.interior.push_back(
            {{a.simplex, c.simplex},
             {static_cast<unsigned char>(a.local), static_cast<unsigned char>(c.local)}});
      } else {
        out.crowded.push_back({a.key(), a.simplex, records[b + 1].simplex, e - b});
      }
      b = e;
    }
  }
}

}  // namespace

FaceTable build_face_table(const std::vector<int>& simplices, int n, long vertex_count,
                           const CertifyOptions& options, Certificate& out) {
  const int width = n + 2;
  const long count = static_cast<long>(simplices.size()) / width;
  // Each simplex under its smallest vertex (the faces that keep it) and its second smallest
  // (the face without the smallest).
  const VertexLists lists = lowest_vertex_lists(simplices, n, vertex_count, 2, nullptr);

  FaceTable table;
  table.simplices = &simplices;
  table.n = n;
  // Reserved, not filled: only the pages written become resident.
  reserve_huge(table.interior, static_cast<std::size_t>(count) * width / 2);
  // Blocks of vertices in parallel, a wave of them at a time, each wave's output appended in
  // block order: the serial loop's sequence, with a wave's worth of copies in flight.
  constexpr long kBlock = 2048;
  constexpr std::size_t kWave = 16;
  std::vector<FaceBlock> wave(kWave);
  for (long start = 0; start < vertex_count; start += kBlock * static_cast<long>(kWave)) {
    const long stop = std::min(vertex_count, start + kBlock * static_cast<long>(kWave));
    parallel_blocks(static_cast<std::size_t>(stop - start), kBlock,
                    [&](std::size_t b, std::size_t first, std::size_t last) {
                      std::vector<FaceRecord> records;
                      gather_faces(simplices, n, lists, start + static_cast<long>(first),
                                   start + static_cast<long>(last), records, wave[b]);
                    });
    for (FaceBlock& block : wave) {
      table.interior.insert(table.interior.end(), block.interior.begin(), block.interior.end());
      table.boundary_faces.insert(table.boundary_faces.end(), block.boundary.begin(),
                                  block.boundary.end());
      for (const FaceBlock::Crowded& c : block.crowded) {
        ++out.nonconforming_faces;
        if (out.nonconforming_faces <= options.max_reported) {
          out.violations.push_back({"non-conforming", c.first, c.second,
                                    std::vector<long>(c.key.begin(), c.key.begin() + n + 1),
                                    "face in " + std::to_string(c.simplices) + " simplices"});
        }
      }
      block.interior.clear();
      block.boundary.clear();
      block.crowded.clear();
    }
  }
  table.boundary = static_cast<long>(table.boundary_faces.size());
  out.boundary_faces = table.boundary;
  out.interior_faces = static_cast<long>(table.interior.size());
  return table;
}

}  // namespace tents::verify::detail
