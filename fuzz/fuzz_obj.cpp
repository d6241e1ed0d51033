// ASCII OBJ triangle meshes read exactly, then SpaceMesh::build.
#include "reader_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return tents::fuzz::fuzz_space_reader(data, size, tents::read_space_obj);
}
