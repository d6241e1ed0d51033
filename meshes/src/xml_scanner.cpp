#include "xml_scanner.hpp"

#include <cctype>

#include "tents/number/error.hpp"
#include "text_scanner.hpp"

namespace tents::detail {
namespace {

constexpr int kEnd = std::char_traits<char>::eof();

bool is_space(int c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

bool is_name_char(int c) {
  return c != kEnd && !is_space(c) && c != '=' && c != '>' && c != '/' && c != '<' && c != '"' &&
         c != '\'';
}

// The five predefined entities; anything else is kept as written.
std::string decode_entities(const std::string& text) {
  static const std::pair<const char*, char> kEntities[] = {
      {"&lt;", '<'}, {"&gt;", '>'}, {"&amp;", '&'}, {"&quot;", '"'}, {"&apos;", '\''}};
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    bool replaced = false;
    if (text[i] == '&') {
      for (const auto& [entity, c] : kEntities) {
        if (text.compare(i, std::char_traits<char>::length(entity), entity) == 0) {
          out.push_back(c);
          i += std::char_traits<char>::length(entity);
          replaced = true;
          break;
        }
      }
    }
    if (!replaced) out.push_back(text[i++]);
  }
  return out;
}

}  // namespace

std::string XmlTag::attribute(const std::string& key, const std::string& fallback) const {
  const auto found = attributes.find(key);
  return found == attributes.end() ? fallback : found->second;
}

XmlScanner::XmlScanner(std::istream& in, std::string name)
    : in_(in), name_(std::move(name)), size_(stream_size(in)) {}

std::optional<std::uintmax_t> XmlScanner::bytes_left() const {
  if (!size_) return std::nullopt;
  return *size_ > consumed_ ? *size_ - consumed_ : 0;
}

int XmlScanner::peek() {
  return in_.rdbuf() == nullptr ? kEnd : in_.rdbuf()->sgetc();
}

int XmlScanner::get() {
  const int c = in_.rdbuf() == nullptr ? kEnd : in_.rdbuf()->sbumpc();
  if (c != kEnd) ++consumed_;
  if (c == '\n') ++line_;
  return c;
}

void XmlScanner::fail(const std::string& message) const {
  throw InputError(name_, line_, message);
}

void XmlScanner::skip_until(const std::string& terminator, const char* what) {
  std::size_t matched = 0;
  while (matched < terminator.size()) {
    const int c = get();
    if (c == kEnd) fail(std::string("unexpected end of file in ") + what);
    if (c == terminator[matched]) {
      ++matched;
    } else {
      matched = c == terminator[0] ? 1 : 0;
    }
  }
}

bool XmlScanner::next_text_token(std::string* token) {
  while (is_space(peek())) get();
  const int first = peek();
  if (first == kEnd || first == '<') return false;
  token->clear();
  while (peek() != kEnd && peek() != '<' && !is_space(peek())) {
    if (token->size() >= kMaxTokenLength) fail("text token too long");
    token->push_back(static_cast<char>(get()));
  }
  return true;
}

bool XmlScanner::next_text_chunk(std::string* chunk, std::size_t max) {
  chunk->clear();
  while (chunk->size() < max) {
    const int c = peek();
    if (c == kEnd || c == '<') break;
    get();
    if (!is_space(c)) chunk->push_back(static_cast<char>(c));
  }
  return !chunk->empty();
}

bool XmlScanner::next_tag(XmlTag* tag) {
  for (;;) {
    int c = get();
    while (c != kEnd && c != '<') c = get();
    if (c == kEnd) return false;
    const long start_line = line_;
    if (peek() == '?') {
      skip_until("?>", "a processing instruction");
      continue;
    }
    if (peek() == '!') {
      get();
      if (peek() == '-') {
        skip_until("-->", "a comment");
      } else {
        skip_until(">", "a declaration");
      }
      continue;
    }
    *tag = XmlTag{};
    tag->line = start_line;
    if (peek() == '/') {
      get();
      tag->closing = true;
    }
    parse_tag_body(tag);
    return true;
  }
}

// name attr="value" ... [/]>
void XmlScanner::parse_tag_body(XmlTag* tag) {
  std::size_t length = 0;
  auto take = [&]() {
    if (++length > kMaxTagLength) fail("tag too long");
    const int c = get();
    if (c == kEnd) fail("unexpected end of file in a tag");
    return c;
  };
  while (is_name_char(peek())) tag->name.push_back(static_cast<char>(take()));
  if (tag->name.empty()) fail("malformed tag");
  for (;;) {
    while (is_space(peek())) take();
    const int c = peek();
    if (c == '>') {
      take();
      return;
    }
    if (c == '/') {
      take();
      if (take() != '>') fail("malformed tag <" + tag->name + ">");
      tag->self_closing = true;
      return;
    }
    std::string key;
    while (is_name_char(peek())) key.push_back(static_cast<char>(take()));
    if (key.empty()) fail("malformed attribute in <" + tag->name + ">");
    while (is_space(peek())) take();
    if (take() != '=') fail("expected '=' after attribute " + key);
    while (is_space(peek())) take();
    const int quote = take();
    if (quote != '"' && quote != '\'') fail("expected a quoted value for attribute " + key);
    std::string value;
    for (int v = take(); v != quote; v = take()) value.push_back(static_cast<char>(v));
    tag->attributes[key] = decode_entities(value);
  }
}

}  // namespace tents::detail
