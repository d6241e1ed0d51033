// Base64 as VTK's inline binary arrays use it (RFC 4648 with padding).

#include "../src/base64.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace tents {
namespace {

std::string encode(const std::string& bytes, std::size_t piece) {
  std::ostringstream out;
  detail::Base64Encoder encoder(out);
  for (std::size_t i = 0; i < bytes.size(); i += piece) {
    const std::string part = bytes.substr(i, piece);
    encoder.write(reinterpret_cast<const unsigned char*>(part.data()), part.size());
  }
  encoder.finish();
  return out.str();
}

TEST(Base64, EncodesAsTheRfcSays) {
  EXPECT_EQ(encode("Man", 3), "TWFu");
  EXPECT_EQ(encode("Ma", 3), "TWE=");
  EXPECT_EQ(encode("M", 3), "TQ==");
  EXPECT_EQ(encode("", 3), "");
  EXPECT_EQ(encode("any carnal pleasure.", 1), "YW55IGNhcm5hbCBwbGVhc3VyZS4=");
}

// Pieces of any size (a group of three split across writes) give the same text, and the
// decoder gives back every byte value.
TEST(Base64, PiecesAndRoundTrip) {
  std::string bytes;
  for (int i = 0; i < 1000; ++i) bytes += static_cast<char>((i * 37) & 0xff);
  const std::string whole = encode(bytes, bytes.size());
  for (const std::size_t piece : {1, 2, 4, 5, 7, 64}) EXPECT_EQ(encode(bytes, piece), whole);
  detail::Base64Decoder decoder;
  std::string back;
  ASSERT_TRUE(decoder.decode(whole.substr(0, 101), back));
  ASSERT_TRUE(decoder.decode(whole.substr(101), back));
  EXPECT_TRUE(decoder.complete());
  EXPECT_EQ(back, bytes);
}

TEST(Base64, DecoderRefusesWhatIsNotBase64) {
  std::string out;
  EXPECT_FALSE(detail::Base64Decoder().decode("TW*u", out));
  EXPECT_FALSE(detail::Base64Decoder().decode("T===", out));
  EXPECT_FALSE(detail::Base64Decoder().decode("TQ=u", out));
  detail::Base64Decoder partial;
  EXPECT_TRUE(partial.decode("TWF", out));
  EXPECT_FALSE(partial.complete());
  // Groups may follow padding: a header encoded on its own, then the data.
  out.clear();
  EXPECT_TRUE(detail::Base64Decoder().decode("TQ==TWFu", out));
  EXPECT_EQ(out, "MMan");
}

}  // namespace
}  // namespace tents
