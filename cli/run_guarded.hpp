#pragma once
// The top of the program: every exception becomes one `error:` line on `err` and a stable
// exit code (formats.md), so that no input and no failure aborts the program.

#include <functional>
#include <iosfwd>

namespace tents::cli {

// Runs body and returns its exit code; on an exception: InputError and FieldError -> 2
// (bad input), std::bad_alloc -> 3 ("out of memory"), any other exception -> 3 ("internal").
int run_guarded(const std::function<int()>& body, std::ostream& err);

}  // namespace tents::cli
