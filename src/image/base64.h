#pragma once
// Base64 (RFC 4648, with padding), for data: URIs of embedded fonts and images.
#include <cstddef>
#include <string>

namespace ambient::image {

std::string base64(const unsigned char* data, size_t n);

}  // namespace ambient::image
