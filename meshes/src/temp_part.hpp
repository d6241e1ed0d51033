#pragma once
// A temporary file beside an output file that collects one part of it (vertex lines,
// simplex lines, ...), so that memory stays bounded while a mesh streams out. The file is
// removed when the part is destroyed, and by a fatal signal (temp_files.hpp).

#include <ostream>
#include <string>

#include "file_output.hpp"
#include "tents/meshes/temp_files.hpp"

namespace tents::detail {

class TempPart {
 public:
  // Creates (truncates) `path`; `output` names the final file in error messages.
  TempPart(std::string path, std::string output);
  ~TempPart();
  TempPart(const TempPart&) = delete;
  TempPart& operator=(const TempPart&) = delete;

  std::ostream& out() { return stream_; }
  // The same buffer as out(), for text a writer formats itself (file_output.hpp).
  FileOutput& bytes() { return file_; }
  // Flushes and closes; throws InputError if anything could not be written.
  void close();
  // Appends the closed part's content to `target`.
  void append_to(std::ostream& target) const;
  // Closes and deletes the file (never throws).
  void remove() noexcept;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string output_;
  TempFileRegistration registration_{path_};  // a fatal signal removes the file too
  FileOutput file_{path_};
  std::ostream stream_{&file_};
};

// Copies a whole file into `target`; throws InputError naming `output` on failure.
void append_file(const std::string& path, std::ostream& target, const std::string& output);

}  // namespace tents::detail
