#pragma once
// Reading text input one line at a time while keeping the line number, so that every reader
// can report `FILE:LINE: message`. Two ways to consume the input:
//  - line mode (next_line): formats with one record per line (Gmsh, native, OFF, OBJ);
//  - token mode (next_token): formats where numbers may wrap lines freely (VTK legacy).
// Tokens are views into the current line: copy them before reading further.

#include <cstdint>
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tents::detail {

// The bytes from the stream's position to its end, when the stream can seek (files and
// strings can; pipes cannot). The position is left where it was.
std::optional<std::uintmax_t> stream_size(std::istream& in);

class TextScanner {
 public:
  // Longer lines are rejected, so a file without newlines cannot exhaust memory at once.
  static constexpr std::size_t kMaxLineLength = std::size_t{1} << 28;

  // With `hash_comments`, lines whose first non-blank character is '#' are skipped like
  // blank lines.
  TextScanner(std::istream& in, std::string name, bool hash_comments);

  // Moves to the next line that is neither blank nor a comment and splits it into tokens.
  // Returns false at the end of the input.
  bool next_line();
  // Like next_line, but throws "unexpected end of file in CONTEXT" at the end of the input.
  void expect_line(std::string_view context);
  // Moves to the next physical line, blank or not (e.g. the free title line of VTK files).
  bool next_raw_line();

  // The tokens and the trimmed text of the current line.
  const std::vector<std::string_view>& tokens() const { return tokens_; }
  std::string_view text() const;

  // The next token, continuing the current line and then the following ones.
  bool next_token(std::string_view* token);
  // Like next_token, but throws "unexpected end of file in CONTEXT" at the end.
  std::string_view expect_token(std::string_view context);
  // The next token without consuming it; false at the end of the input.
  bool peek_token(std::string_view* token);

  const std::string& name() const { return name_; }
  // The bytes of the input not read yet: after the current line in line mode, from the
  // next token on in token mode. Unknown when the stream cannot tell its size.
  std::optional<std::uintmax_t> bytes_left() const;
  // The bytes read so far, up to the end of the current line (its newline included).
  std::uintmax_t bytes_read() const { return consumed_; }
  // The 1-based number of the current line (0 before the first one).
  long line() const { return line_number_; }
  [[noreturn]] void fail(const std::string& message) const;
  [[noreturn]] void fail_end_of_file(std::string_view context) const;

 private:
  bool load_line();
  void split();

  std::istream& in_;
  std::string name_;
  bool hash_comments_;
  std::string line_;
  std::vector<std::string_view> tokens_;
  std::size_t next_token_ = 0;
  long line_number_ = 0;
  std::optional<std::uintmax_t> size_;  // bytes from the starting position to the end
  std::uintmax_t consumed_ = 0;
  bool line_has_newline_ = false;
};

}  // namespace tents::detail
