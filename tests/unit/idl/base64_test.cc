#include "idl/json/base64.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace pmesh::json {
namespace {

std::vector<uint8_t> bytes_of(std::string_view s) {
  return {s.begin(), s.end()};
}

TEST(Base64, Rfc4648Vectors) {
  const std::pair<const char*, const char*> vectors[] = {{"", ""},
                                                         {"f", "Zg=="},
                                                         {"fo", "Zm8="},
                                                         {"foo", "Zm9v"},
                                                         {"foob", "Zm9vYg=="},
                                                         {"fooba", "Zm9vYmE="},
                                                         {"foobar", "Zm9vYmFy"}};
  for (const auto& [plain, encoded] : vectors) {
    EXPECT_EQ(base64_encode(bytes_of(plain)), encoded);
    EXPECT_EQ(base64_decode(encoded), bytes_of(plain));
  }
}

TEST(Base64, EveryByteValueRoundTrips) {
  std::vector<uint8_t> all;
  for (int i = 0; i < 256; ++i)
    all.push_back(static_cast<uint8_t>(i));
  for (std::size_t n = 250; n <= 256; ++n) {
    const std::vector<uint8_t> part(all.begin(), all.begin() + static_cast<long>(n));
    EXPECT_EQ(base64_decode(base64_encode(part)), part);
  }
}

TEST(Base64, RejectsBadText) {
  EXPECT_THROW(base64_decode("Zg="), std::invalid_argument);       // length
  EXPECT_THROW(base64_decode("Z*=="), std::invalid_argument);      // alphabet
  EXPECT_THROW(base64_decode("Zg==Zg=="), std::invalid_argument);  // padding in the middle
  EXPECT_THROW(base64_decode("Z=g="), std::invalid_argument);      // data after padding
  EXPECT_THROW(base64_decode("Zm9v\n"), std::invalid_argument);
}

}  // namespace
}  // namespace pmesh::json
