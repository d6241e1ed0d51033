#pragma once
// The one error type for bad input: the CLI prints it as `error: FILE:LINE: message`, exit 2.

#include <stdexcept>
#include <string>

namespace tents {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, long line, const std::string& message)
      : std::runtime_error(message), file_(std::move(file)), line_(line) {}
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
