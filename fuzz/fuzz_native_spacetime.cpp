// Native .stm space-time meshes (any n), then certify.
#include "reader_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return tents::fuzz::fuzz_spacetime_reader(data, size, tents::read_spacetime_native);
}
