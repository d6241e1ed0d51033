#pragma once
// A file written through one buffer of our own: the writers format numbers straight into it
// (reserve / commit), and std::ostream output (headers, the Gmsh writer's lines) goes
// through the same buffer, so the two kinds of output stay in order without a second copy.
// A whole file appended to it is copied by the kernel (copy_file_range), not through user
// space: assembling a large space-time mesh from its parts then costs one in-kernel copy.

#include <cstddef>
#include <memory>
#include <streambuf>
#include <string>

namespace tents::detail {

class FileOutput final : public std::streambuf {
 public:
  static constexpr std::size_t kBufferBytes = std::size_t{1} << 17;

  // Creates (truncates) `path`; is_open() says whether that worked.
  explicit FileOutput(const std::string& path);
  ~FileOutput() override;
  FileOutput(const FileOutput&) = delete;
  FileOutput& operator=(const FileOutput&) = delete;

  bool is_open() const { return fd_ >= 0; }
  // The file could not be created, or a write failed: its content is incomplete.
  bool failed() const { return failed_; }

  // At least n <= kBufferBytes free bytes to format into; commit(end) keeps those up to end.
  char* reserve(std::size_t n) {
    if (static_cast<std::size_t>(epptr() - pptr()) < n) flush_buffer();
    return pptr();
  }
  void commit(char* end) { pbump(static_cast<int>(end - pptr())); }
  void put(char c) { *reserve(1) = c, pbump(1); }
  void write(const char* data, std::size_t n) { xsputn(data, static_cast<std::streamsize>(n)); }

  // Writes out the buffer, then the whole content of the file at `path` after it. Any but
  // `appended` marks the output failed as well.
  enum class Appended { appended, cannot_open, failed };
  Appended append_file(const std::string& path);
  // Writes out the buffer and closes the file; false if anything could not be written.
  bool close();
  // Closes the file, dropping what is still buffered (never throws).
  void discard() noexcept;

 protected:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* data, std::streamsize n) override;
  int sync() override;

 private:
  void flush_buffer();
  void write_through(const char* data, std::size_t n);

  int fd_ = -1;
  bool failed_ = false;
  std::unique_ptr<char[]> buffer_;
};

}  // namespace tents::detail
