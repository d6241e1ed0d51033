#pragma once
// The one error type for bad input: the CLI prints it as `error: FILE:LINE: message`, exit 2.

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace tents {

// Messages quote pieces of the input, and the input may be any bytes: the stored message is
// printable ASCII (other bytes as \xNN, so no escape sequence reaches a terminal and no
// line break splits the one-line `error:` report) and at most kMaxMessage characters plus "...".
inline std::string printable_message(const std::string& message) {
  constexpr std::size_t kMaxMessage = 400;
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(std::min(message.size(), kMaxMessage) + 4);
  for (const char c : message) {
    const auto byte = static_cast<unsigned char>(c);
    const bool plain = byte >= 0x20 && byte < 0x7f;
    if (out.size() + (plain ? 1 : 4) > kMaxMessage) {
      out += "...";
      break;
    }
    if (plain) {
      out += c;
    } else {
      out += "\\x";
      out += kHex[byte >> 4];
      out += kHex[byte & 0xf];
    }
  }
  return out;
}

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, long line, const std::string& message)
      : std::runtime_error(printable_message(message)), file_(std::move(file)), line_(line) {}
  const std::string& file() const { return file_; }
  long line() const { return line_; }  // 0 when the error is not tied to a line
  // "FILE:LINE: message" (or "FILE: message" without a line).
  std::string located() const {
    std::string out = file_;
    if (line_ > 0) out += ":" + std::to_string(line_);
    return out + ": " + what();
  }

 private:
  std::string file_;
  long line_;
};

}  // namespace tents
