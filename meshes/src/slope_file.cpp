// Per-vertex slope files: one exact number per line, in the mesh's vertex order.

#include <algorithm>
#include <fstream>

#include "numbers.hpp"
#include "tents/meshes/readers.hpp"
#include "tents/number/error.hpp"
#include "text_scanner.hpp"

namespace tents {

std::vector<Rational> read_slope_stream(std::istream& in, const std::string& name,
                                        std::size_t expected_count) {
  detail::TextScanner scan(in, name, true);
  std::vector<Rational> slopes;
  // The count comes from the mesh, not from this file: a short file is reported where it
  // ends, but nothing is reserved beyond what its bytes can hold.
  const auto left = scan.bytes_left();
  const std::size_t can_hold = left ? static_cast<std::size_t>(*left / 2 + 1) : expected_count;
  slopes.reserve(detail::capped_reserve(std::min(expected_count, can_hold)));
  while (scan.next_line()) {
    if (scan.tokens().size() != 1) {
      scan.fail("expected one slope per line, got " + std::to_string(scan.tokens().size()) +
                " numbers");
    }
    if (slopes.size() == expected_count) {
      scan.fail("slope file has more than " + std::to_string(expected_count) +
                " values, the mesh has " + std::to_string(expected_count) + " vertices");
    }
    Rational slope = detail::parse_number(scan.tokens()[0], "slope", name, scan.line());
    detail::require_positive_slope(slope, name, scan.line());
    slopes.push_back(std::move(slope));
  }
  if (slopes.size() != expected_count) {
    scan.fail("slope file has " + std::to_string(slopes.size()) + " values, the mesh has " +
              std::to_string(expected_count) + " vertices");
  }
  return slopes;
}

std::vector<Rational> read_slope_file(const std::string& path, std::size_t expected_count) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open file");
  return read_slope_stream(in, path, expected_count);
}

}  // namespace tents
