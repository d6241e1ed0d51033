// Slope files (--slope-file): the first byte is the vertex count the mesh would have
// (0..31), the rest is the file. Contract: exactly that many finite positive values, or
// tents::InputError.
#include <sstream>

#include "fuzz_input.hpp"
#include "reader_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tents::fuzz::FuzzInput input(data, size);
  const std::size_t expected = input.byte() % 32;
  std::istringstream in(input.rest_as_string());
  try {
    const auto slopes = tents::read_slope_stream(in, "fuzz-input", expected);
    tents::fuzz::require(slopes.size() == expected, "slope file: wrong number of values");
    for (const auto& s : slopes) tents::fuzz::require(s > 0, "slope file: non-positive slope");
  } catch (const tents::InputError& e) {
    tents::fuzz::check_message(e);
  }
  return 0;
}
