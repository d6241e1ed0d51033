#include "temp_part.hpp"

#include <cstdio>
#include <fstream>

#include "tents/number/error.hpp"

namespace tents::detail {

TempPart::TempPart(std::string path, std::string output)
    : path_(std::move(path)), output_(std::move(output)) {
  if (!file_.is_open()) {
    throw InputError(output_, 0, "cannot create the temporary file " + path_ + " beside it");
  }
}

TempPart::~TempPart() {
  remove();
}

void TempPart::close() {
  if (!file_.close() || stream_.fail())
    throw InputError(output_, 0, "cannot write the temporary file " + path_);
}

void TempPart::append_to(std::ostream& target) const {
  append_file(path_, target, output_);
}

void TempPart::remove() noexcept {
  file_.discard();
  std::remove(path_.c_str());
}

void append_file(const std::string& path, std::ostream& target, const std::string& output) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(output, 0, "cannot reopen the temporary file " + path);
  // A plain buffer loop: `target << in.rdbuf()` sets failbit on an empty part.
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    target.write(buffer, in.gcount());
    if (!target) throw InputError(output, 0, "cannot write the output file");
  }
  if (in.bad()) throw InputError(output, 0, "cannot read the temporary file " + path);
}

}  // namespace tents::detail
