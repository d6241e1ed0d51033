#pragma once
// Base64 (RFC 4648, with '=' padding) for the inline binary data arrays of VTK XML files:
// an encoder that streams bytes out in constant memory, and a decoder that takes the text
// in chunks.

#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>

namespace tents::detail {

class Base64Encoder {
 public:
  explicit Base64Encoder(std::ostream& out) : out_(out) {}
  void write(const unsigned char* bytes, std::size_t count);
  // Writes out the last partial group with its padding; call once at the end.
  void finish();

 private:
  void flush_text();
  void encode_groups(const unsigned char* bytes, std::size_t groups);
  std::ostream& out_;
  unsigned char pending_[3] = {0, 0, 0};
  int pending_count_ = 0;
  std::string text_;  // encoded text collected before it goes to the stream
};

// Appends the little-endian bytes of `value` (a double's IEEE 754 bits, an integer).
void append_little_endian(std::string& out, std::uint64_t bits, int bytes);

class Base64Decoder {
 public:
  // Decodes `text` (no whitespace) and appends the bytes to `out`. '=' ends a group of four;
  // more groups may follow it (VTK encodes the header and the data of compressed arrays
  // separately). False on a character outside the alphabet or misplaced padding.
  bool decode(std::string_view text, std::string& out);
  // True when the text so far ended on a whole group of four.
  bool complete() const { return count_ == 0; }

 private:
  std::uint32_t group_ = 0;
  int count_ = 0;    // characters of the current group seen
  int padding_ = 0;  // '=' seen in the current group
};

}  // namespace tents::detail
