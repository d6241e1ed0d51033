#pragma once
// Temporary files that must not outlive the program: the parts of outputs being written
// (`*.tents-tmp-*`) are registered while they exist, and a fatal signal (SIGINT, SIGTERM,
// ...) removes every registered file before the program dies of that signal. Error paths
// remove them through their owners' destructors; this covers the paths that run no
// destructor.

#include <string>

namespace tents {

// Registers a path for the lifetime of this object (it does not create or remove the file;
// its owner does). `path` must outlive the registration and not change. When the table of
// registered paths is full the path is simply not registered (its owner still removes it
// on every path but a signal).
class TempFileRegistration {
 public:
  explicit TempFileRegistration(const std::string& path) noexcept;
  ~TempFileRegistration();
  TempFileRegistration(const TempFileRegistration&) = delete;
  TempFileRegistration& operator=(const TempFileRegistration&) = delete;

 private:
  int slot_;
};

// Installs the handlers of SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGXFSZ and SIGABRT:
// unlink every registered path (async-signal-safe calls only), then die of the same signal
// with its default action, so the exit status is the signal's. Signals ignored when the
// program starts (nohup) stay ignored.
void install_temp_file_cleanup();

// What the handlers do before dying: unlinks every registered path (async-signal-safe).
void remove_registered_temp_files() noexcept;

// The number of paths registered now (for tests).
int registered_temp_file_count() noexcept;

}  // namespace tents
