#pragma once
namespace tents::cli {
inline constexpr const char* kVersion = TENTS_VERSION;
}  // namespace tents::cli
