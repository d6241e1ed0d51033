#include "file_output.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

namespace tents::detail {

FileOutput::FileOutput(const std::string& path) : buffer_(new char[kBufferBytes]) {
  // The mode std::ofstream creates files with (before the umask).
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  failed_ = fd_ < 0;
  setp(buffer_.get(), buffer_.get() + kBufferBytes);
}

FileOutput::~FileOutput() {
  if (fd_ >= 0) ::close(fd_);
}

void FileOutput::write_through(const char* data, std::size_t n) {
  while (n > 0 && !failed_ && fd_ >= 0) {
    const ssize_t written = ::write(fd_, data, n);
    if (written < 0) {
      if (errno == EINTR) continue;
      failed_ = true;
      return;
    }
    data += written;
    n -= static_cast<std::size_t>(written);
  }
}

// After a failure the buffer is still emptied, so that formatting goes on harmlessly and
// the failure is reported once, by close().
void FileOutput::flush_buffer() {
  write_through(pbase(), static_cast<std::size_t>(pptr() - pbase()));
  setp(buffer_.get(), buffer_.get() + kBufferBytes);
}

FileOutput::int_type FileOutput::overflow(int_type c) {
  flush_buffer();
  if (failed()) return traits_type::eof();
  if (!traits_type::eq_int_type(c, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
  }
  return traits_type::not_eof(c);
}

std::streamsize FileOutput::xsputn(const char* data, std::streamsize n) {
  const auto size = static_cast<std::size_t>(n);
  if (size > static_cast<std::size_t>(epptr() - pptr())) {
    flush_buffer();
    if (size >= kBufferBytes) {
      write_through(data, size);
      return failed() ? 0 : n;
    }
  }
  std::memcpy(pptr(), data, size);
  pbump(static_cast<int>(size));
  return n;
}

int FileOutput::sync() {
  flush_buffer();
  return failed() ? -1 : 0;
}

FileOutput::Appended FileOutput::append_file(const std::string& path) {
  flush_buffer();
  const int in = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (in < 0) {
    failed_ = true;
    return Appended::cannot_open;
  }
  // The part's size, known before copying: some filesystems report a copy_file_range of
  // nothing instead of an error, and the same bytes are then copied through user space.
  struct stat status {};
  if (::fstat(in, &status) != 0) failed_ = true;
  const auto size = static_cast<std::uint64_t>(status.st_size);
  std::uint64_t total = 0;
  bool in_kernel = true;
  while (!failed()) {
    ssize_t copied = 0;
    if (in_kernel) {
      copied = ::copy_file_range(in, nullptr, fd_, nullptr, std::size_t{1} << 30, 0);
      if ((copied < 0 &&
           (errno == EXDEV || errno == EINVAL || errno == ENOSYS || errno == EOPNOTSUPP)) ||
          (copied == 0 && total < size)) {
        in_kernel = false;  // the input's offset is where the kernel stopped
        continue;
      }
    } else {
      // The buffer is empty here (flushed above, and never filled in this loop).
      copied = ::read(in, buffer_.get(), kBufferBytes);
      if (copied > 0) write_through(buffer_.get(), static_cast<std::size_t>(copied));
    }
    if (copied == 0) break;
    if (copied < 0) {
      if (errno == EINTR) continue;
      // A failed write (ENOSPC, EFBIG) or read: either way the output is incomplete.
      failed_ = true;
      break;
    }
    total += static_cast<std::uint64_t>(copied);
  }
  // Nothing writes a part once it is closed: any other length is a lost or foreign byte.
  if (total != size) failed_ = true;
  ::close(in);
  return failed() ? Appended::failed : Appended::appended;
}

bool FileOutput::close() {
  flush_buffer();
  if (fd_ >= 0 && ::close(fd_) != 0) failed_ = true;
  fd_ = -1;
  return !failed_;
}

void FileOutput::discard() noexcept {
  setp(buffer_.get(), buffer_.get() + kBufferBytes);
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

}  // namespace tents::detail
