#pragma once
// A minimal XML tag scanner for VTK XML files (no new dependency): start and end tags with
// their attributes, and the whitespace-separated tokens of the text between tags. Comments,
// processing instructions (<?xml ...?>) and declarations (<!...>) are skipped. Line numbers
// are tracked for messages. Tag and token sizes are capped so hostile input cannot exhaust
// memory.

#include <cstdint>
#include <istream>
#include <map>
#include <optional>
#include <string>

namespace tents::detail {

struct XmlTag {
  std::string name;
  std::map<std::string, std::string> attributes;
  bool closing = false;       // </name>
  bool self_closing = false;  // <name ... />
  long line = 0;

  // The attribute, or `fallback` when absent.
  std::string attribute(const std::string& key, const std::string& fallback = "") const;
};

class XmlScanner {
 public:
  static constexpr std::size_t kMaxTagLength = std::size_t{1} << 20;
  static constexpr std::size_t kMaxTokenLength = std::size_t{1} << 16;

  XmlScanner(std::istream& in, std::string name);

  // The next tag, skipping any text before it. False at the end of the input.
  bool next_tag(XmlTag* tag);
  // The next token of the text before the next tag; false when a tag (or the end) comes
  // first, which is then left for next_tag.
  bool next_text_token(std::string* token);
  // Up to `max` characters of the text before the next tag, whitespace dropped (base64 data
  // may be one line of any length); false when a tag (or the end) comes first.
  bool next_text_chunk(std::string* chunk, std::size_t max);

  const std::string& name() const { return name_; }
  long line() const { return line_; }
  // The bytes not read yet, when the stream can tell its size (see stream_size).
  std::optional<std::uintmax_t> bytes_left() const;
  [[noreturn]] void fail(const std::string& message) const;

 private:
  int peek();
  int get();
  void skip_until(const std::string& terminator, const char* what);
  void parse_tag_body(XmlTag* tag);

  std::istream& in_;
  std::string name_;
  long line_ = 1;
  std::optional<std::uintmax_t> size_;
  std::uintmax_t consumed_ = 0;
};

}  // namespace tents::detail
