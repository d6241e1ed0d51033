#include "text_scanner.hpp"

#include "tents/number/error.hpp"

namespace tents::detail {
namespace {

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

}  // namespace

TextScanner::TextScanner(std::istream& in, std::string name, bool hash_comments)
    : in_(in), name_(std::move(name)), hash_comments_(hash_comments) {
  size_ = stream_size(in_);
}

std::optional<std::uintmax_t> stream_size(std::istream& in) {
  std::streambuf* buffer = in.rdbuf();
  if (buffer == nullptr) return std::nullopt;
  const auto start = buffer->pubseekoff(0, std::ios::cur, std::ios::in);
  if (start == std::streampos(-1)) return std::nullopt;
  const auto end = buffer->pubseekoff(0, std::ios::end, std::ios::in);
  if (buffer->pubseekpos(start, std::ios::in) != start || end == std::streampos(-1) ||
      end < start) {
    return std::nullopt;
  }
  return static_cast<std::uintmax_t>(end - start);
}

std::optional<std::uintmax_t> TextScanner::bytes_left() const {
  if (!size_) return std::nullopt;
  std::uintmax_t left = *size_ > consumed_ ? *size_ - consumed_ : 0;
  if (next_token_ < tokens_.size()) {
    const auto offset = static_cast<std::size_t>(tokens_[next_token_].data() - line_.data());
    left += line_.size() - offset + (line_has_newline_ ? 1 : 0);
  }
  return left;
}

bool TextScanner::load_line() {
  line_.clear();
  tokens_.clear();
  next_token_ = 0;
  std::streambuf* buffer = in_.rdbuf();
  if (buffer == nullptr) return false;
  int c = buffer->sbumpc();
  if (c == std::char_traits<char>::eof()) return false;
  ++line_number_;
  ++consumed_;
  while (c != std::char_traits<char>::eof() && c != '\n') {
    if (line_.size() >= kMaxLineLength) {
      fail("line longer than " + std::to_string(kMaxLineLength) + " characters");
    }
    line_.push_back(static_cast<char>(c));
    c = buffer->sbumpc();
    if (c != std::char_traits<char>::eof()) ++consumed_;
  }
  line_has_newline_ = c == '\n';
  return true;
}

void TextScanner::split() {
  tokens_.clear();
  const std::string_view all(line_);
  std::size_t i = 0;
  while (i < all.size()) {
    while (i < all.size() && is_blank(all[i])) ++i;
    const std::size_t start = i;
    while (i < all.size() && !is_blank(all[i])) ++i;
    if (i > start) tokens_.push_back(all.substr(start, i - start));
  }
}

bool TextScanner::next_line() {
  while (load_line()) {
    split();
    if (tokens_.empty()) continue;
    if (hash_comments_ && tokens_.front().front() == '#') continue;
    // Line mode consumes the whole line: token mode continues on the next one.
    next_token_ = tokens_.size();
    return true;
  }
  return false;
}

void TextScanner::expect_line(std::string_view context) {
  if (!next_line()) fail_end_of_file(context);
}

bool TextScanner::next_raw_line() {
  if (!load_line()) return false;
  split();
  next_token_ = tokens_.size();
  return true;
}

std::string_view TextScanner::text() const {
  if (tokens_.empty()) return {};
  const char* begin = tokens_.front().data();
  const char* end = tokens_.back().data() + tokens_.back().size();
  return std::string_view(begin, static_cast<std::size_t>(end - begin));
}

bool TextScanner::peek_token(std::string_view* token) {
  while (next_token_ >= tokens_.size()) {
    if (!load_line()) return false;
    split();
    if (hash_comments_ && !tokens_.empty() && tokens_.front().front() == '#') tokens_.clear();
  }
  *token = tokens_[next_token_];
  return true;
}

bool TextScanner::next_token(std::string_view* token) {
  if (!peek_token(token)) return false;
  ++next_token_;
  return true;
}

std::string_view TextScanner::expect_token(std::string_view context) {
  std::string_view token;
  if (!next_token(&token)) fail_end_of_file(context);
  return token;
}

void TextScanner::fail(const std::string& message) const {
  // Line 0 is for errors that no line of the file causes: nothing read means nothing there.
  if (line_number_ == 0) throw InputError(name_, 1, "the file is empty (" + message + ")");
  throw InputError(name_, line_number_, message);
}

void TextScanner::fail_end_of_file(std::string_view context) const {
  fail("unexpected end of file in " + std::string(context));
}

}  // namespace tents::detail
