// ASCII OFF triangle meshes read exactly, then SpaceMesh::build. (PLY goes through
// OpenMesh, a third-party parser that reads files by path only: not fuzzed here.)
#include "reader_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return tents::fuzz::fuzz_space_reader(data, size, tents::read_space_off);
}
