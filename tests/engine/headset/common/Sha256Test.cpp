#include <gtest/gtest.h>

#include <string>

#include "headset/common/Sha256.h"

namespace plumb {
namespace {

std::string hex(const std::string& text) {
  return Sha256::toHex(Sha256::of(text.data(), text.size()));
}

TEST(Sha256, MatchesFipsVectors) {
  EXPECT_EQ(hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, StreamingEqualsOneShot) {
  std::string data(100000, '\0');
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = char(i * 31 + 7);
  Sha256 streamed;
  for (std::size_t at = 0; at < data.size();) {
    const std::size_t step = std::min<std::size_t>(data.size() - at, 1 + at % 97);
    streamed.update(data.data() + at, step);
    at += step;
  }
  EXPECT_EQ(Sha256::toHex(streamed.finish()), hex(data));
  EXPECT_EQ(hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

}  // namespace
}  // namespace plumb
