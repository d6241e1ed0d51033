#pragma once
// A finding: print what broke and abort, so that libFuzzer (or gdb on a replay) stops at the
// first wrong answer with a stack. Used for disagreements; crashes and sanitizer reports
// stop the run by themselves.

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace tents::fuzz {

[[noreturn]] inline void finding(const char* what) {
  std::fprintf(stderr, "FUZZ FINDING: %s\n", what);
  std::fflush(stderr);
  std::abort();
}

inline void require(bool condition, const char* what) {
  if (!condition) finding(what);
}

// The predicates' contract for NaN and infinity: rejected (std::domain_error from the exact
// stage), never decided.
template <class Call>
void require_rejected(const Call& call, const char* what) {
  try {
    call();
  } catch (const std::domain_error&) {
    return;
  }
  finding(what);
}

}  // namespace tents::fuzz
