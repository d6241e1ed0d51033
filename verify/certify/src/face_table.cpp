// The face table: every simplex lists its n + 2 faces (n + 1 vertex ids each) as sorted
// tuples; sorting the (key, simplex, local index) records puts copies of a face next to each
// other, and one scan counts them. No hash map, no per-face allocation.

#include <algorithm>
#include <cstdint>

#include "internal.hpp"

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

}  // namespace

FaceTable build_face_table(const std::vector<int>& simplices, int n, const CertifyOptions& options,
                           Certificate& out) {
  const int width = n + 2;
  const long count = static_cast<long>(simplices.size()) / width;
  std::vector<FaceRecord> records;
  records.reserve(simplices.size());
  for (long s = 0; s < count; ++s) {
    std::array<std::pair<int, int>, 5> sorted{};  // (vertex id, local index)
    for (int i = 0; i < width; ++i) sorted[i] = {simplices[s * width + i], i};
    for (int i = 1; i < width; ++i) {  // insertion sort: at most five entries
      for (int j = i; j > 0 && sorted[j] < sorted[j - 1]; --j) std::swap(sorted[j], sorted[j - 1]);
    }
    bool repeated = false;
    for (int i = 1; i < width; ++i) repeated = repeated || sorted[i].first == sorted[i - 1].first;
    // A simplex naming a vertex twice (welding can do that) has no n-faces; its zero
    // volume is already a violation.
    if (repeated) continue;
    for (int skip = 0; skip < width; ++skip) {
      FaceKey key{-1, -1, -1, -1};
      for (int i = 0, j = 0; i < width; ++i) {
        if (i != skip) key[j++] = sorted[i].first;
      }
      records.push_back(pack(key, static_cast<int>(s), sorted[skip].second));
    }
  }
  std::sort(records.begin(), records.end());

  FaceTable table;
  for (std::size_t begin = 0; begin < records.size();) {
    std::size_t end = begin + 1;
    while (end < records.size() && records[end].same_face(records[begin])) ++end;
    const FaceRecord& a = records[begin];
    if (end - begin == 1) {
      ++table.boundary;
      table.boundary_faces.push_back({a.key(), a.simplex, a.local});
    } else if (end - begin == 2) {
      const FaceRecord& b = records[begin + 1];
      table.interior.push_back({a.key(), {a.simplex, b.simplex}, {a.local, b.local}});
    } else {
      ++out.nonconforming_faces;
      if (out.nonconforming_faces <= options.max_reported) {
        const FaceKey key = a.key();
        out.violations.push_back({"non-conforming", a.simplex, records[begin + 1].simplex,
                                  std::vector<long>(key.begin(), key.begin() + n + 1),
                                  "face in " + std::to_string(end - begin) + " simplices"});
      }
    }
    begin = end;
  }
  out.boundary_faces = table.boundary;
  out.interior_faces = static_cast<long>(table.interior.size());
  return table;
}

}  // namespace tents::verify::detail
