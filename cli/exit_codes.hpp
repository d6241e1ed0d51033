#pragma once
// The stable exit codes of the tents program (formats.md).

namespace tents::cli {

inline constexpr int kSuccess = 0;       // pitch: slab complete; certify: CERTIFIED
inline constexpr int kNotCompleted = 1;  // pitch: front stuck; certify: NOT CERTIFIED
inline constexpr int kBadInput = 2;      // bad input or usage, one `error:` line on stderr
// Out of memory, or a bug (an exception that is not about the input): one `error:` line.
inline constexpr int kInternalError = 3;

}  // namespace tents::cli
