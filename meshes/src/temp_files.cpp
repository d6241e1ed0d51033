#include "tents/meshes/temp_files.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>

namespace tents {
namespace {

// A fixed table, so that the signal handler reads it without locks or allocation: a
// handler may interrupt the program anywhere, registration included. A slot holds the path
// (its owner's string) or nullptr.
constexpr int kSlots = 256;
std::atomic<const char*> g_slots[kSlots];
static_assert(std::atomic<const char*>::is_always_lock_free,
              "the signal handler needs lock-free slots");

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGXFSZ, SIGABRT};

extern "C" void remove_temp_files_and_die(int signal_number) {
  remove_registered_temp_files();
  // SA_RESETHAND has restored the default action, and the signal is blocked while this
  // handler runs: raised again, it is delivered on return and ends the program as the
  // first one would have.
  raise(signal_number);
}

}  // namespace

TempFileRegistration::TempFileRegistration(const std::string& path) noexcept : slot_(-1) {
  for (int i = 0; i < kSlots; ++i) {
    const char* expected = nullptr;
    if (g_slots[i].compare_exchange_strong(expected, path.c_str())) {
      slot_ = i;
      return;
    }
  }
}

TempFileRegistration::~TempFileRegistration() {
  if (slot_ >= 0) g_slots[slot_].store(nullptr);
}

void remove_registered_temp_files() noexcept {
  for (auto& slot : g_slots) {
    const char* path = slot.load();
    if (path != nullptr) unlink(path);
  }
}

int registered_temp_file_count() noexcept {
  int count = 0;
  for (const auto& slot : g_slots) count += slot.load() != nullptr ? 1 : 0;
  return count;
}

void install_temp_file_cleanup() {
  for (const int signal_number : kSignals) {
    struct sigaction old_action {};
    if (sigaction(signal_number, nullptr, &old_action) != 0) continue;
    if (old_action.sa_handler == SIG_IGN) continue;
    struct sigaction action {};
    action.sa_handler = remove_temp_files_and_die;
    sigemptyset(&action.sa_mask);
    // Every other cleanup signal waits while one handler unlinks.
    for (const int other : kSignals) sigaddset(&action.sa_mask, other);
    action.sa_flags = SA_RESETHAND;
    sigaction(signal_number, &action, nullptr);
  }
}

}  // namespace tents
