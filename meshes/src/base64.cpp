#include "base64.hpp"

namespace tents::detail {
namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

int value_of(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

constexpr std::size_t kTextChunk = 1 << 16;

}  // namespace

void Base64Encoder::write(const unsigned char* bytes, std::size_t count) {
  std::size_t i = 0;
  if (pending_count_ > 0) {
    while (pending_count_ < 3 && i < count) pending_[pending_count_++] = bytes[i++];
    if (pending_count_ < 3) return;
    pending_count_ = 0;
    encode_groups(pending_, 1);
  }
  const std::size_t groups = (count - i) / 3;
  encode_groups(bytes + i, groups);
  i += 3 * groups;
  while (i < count) pending_[pending_count_++] = bytes[i++];
  if (text_.size() >= kTextChunk) flush_text();
}

void Base64Encoder::encode_groups(const unsigned char* bytes, std::size_t groups) {
  const std::size_t start = text_.size();
  text_.resize(start + 4 * groups);
  char* out = text_.data() + start;
  for (std::size_t g = 0; g < groups; ++g, bytes += 3, out += 4) {
    const std::uint32_t group =
        (std::uint32_t{bytes[0]} << 16) | (std::uint32_t{bytes[1]} << 8) | bytes[2];
    out[0] = kAlphabet[(group >> 18) & 63];
    out[1] = kAlphabet[(group >> 12) & 63];
    out[2] = kAlphabet[(group >> 6) & 63];
    out[3] = kAlphabet[group & 63];
  }
}

void Base64Encoder::finish() {
  if (pending_count_ > 0) {
    const std::uint32_t group = (std::uint32_t{pending_[0]} << 16) |
                                (pending_count_ > 1 ? std::uint32_t{pending_[1]} << 8 : 0);
    text_ += kAlphabet[(group >> 18) & 63];
    text_ += kAlphabet[(group >> 12) & 63];
    text_ += pending_count_ > 1 ? kAlphabet[(group >> 6) & 63] : '=';
    text_ += '=';
    pending_count_ = 0;
  }
  flush_text();
}

void Base64Encoder::flush_text() {
  out_.write(text_.data(), static_cast<std::streamsize>(text_.size()));
  text_.clear();
}

void append_little_endian(std::string& out, std::uint64_t bits, int bytes) {
  for (int i = 0; i < bytes; ++i) out += static_cast<char>((bits >> (8 * i)) & 0xff);
}

bool Base64Decoder::decode(std::string_view text, std::string& out) {
  for (const char c : text) {
    int v = 0;
    if (c == '=') {
      // Padding fills the third and/or fourth place of a group only.
      if (count_ < 2) return false;
      ++padding_;
    } else {
      v = value_of(c);
      if (v < 0 || padding_ > 0) return false;
    }
    group_ = (group_ << 6) | static_cast<std::uint32_t>(v);
    if (++count_ == 4) {
      const int bytes = 3 - padding_;
      for (int i = 0; i < bytes; ++i) out += static_cast<char>((group_ >> (16 - 8 * i)) & 0xff);
      group_ = 0;
      count_ = 0;
      padding_ = 0;
    }
  }
  return true;
}

}  // namespace tents::detail
