#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace rehab::render {

// RFC 4648 base64 (standard alphabet, '=' padding), for data: URIs.
std::string base64(const std::uint8_t* data, std::size_t size);
inline std::string base64(const std::vector<std::uint8_t>& bytes) { return base64(bytes.data(), bytes.size()); }
inline std::string base64(const std::string& bytes) {
  return base64(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

}  // namespace rehab::render
