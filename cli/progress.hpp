#pragma once
// A one-line progress display on stderr for long runs, only when stderr is a terminal and
// --quiet was not given; redrawn at most twice a second.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace tents::cli {

class Progress {
 public:
  explicit Progress(bool quiet) : enabled_(!quiet && isatty(STDERR_FILENO) == 1) {}
  ~Progress() { clear(); }
  template <class Describe>
  void tick(long count, const Describe& describe) {
    if (!enabled_ || (count & 1023) != 0) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(500)) return;
    last_ = now;
    const std::string line = describe();
    std::fprintf(stderr, "\r%s\033[K", line.c_str());
    shown_ = true;
  }
  void clear() {
    if (shown_) std::fprintf(stderr, "\r\033[K");
    shown_ = false;
  }

 private:
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace tents::cli
