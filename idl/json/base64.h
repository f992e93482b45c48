// Base64 (RFC 4648, standard alphabet, with padding): how octet sequences (camera images) appear
// in JSON.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace pmesh::json {

std::string base64_encode(std::span<const uint8_t> bytes);

// Decodes `text`; throws std::invalid_argument saying what is wrong and at which character.
// Whitespace is not allowed; padding is required for lengths not a multiple of 3.
std::vector<uint8_t> base64_decode(std::string_view text);

}  // namespace pmesh::json
