// SHA-256 (FIPS 180-4), for the firmware image and log hashes in a trace's
// sidecar. Incremental: update() as bytes are written, hex() at the end.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace c30::trace {

class Sha256 {
 public:
  Sha256();
  void update(const void* data, size_t size);
  void update(std::string_view s) { update(s.data(), s.size()); }
  std::array<uint8_t, 32> digest();  // finishes; the object must not be updated afterwards
  std::string hex();                 // digest() as 64 lowercase hex digits

 private:
  void block(const uint8_t* p);
  std::array<uint32_t, 8> h_;
  std::array<uint8_t, 64> buffer_{};
  size_t buffered_ = 0;
  uint64_t length_ = 0;  // bytes
};

std::string sha256_hex(std::string_view data);
// Hash of a file's bytes; throws TraceError if it cannot be read.
std::string sha256_file(const std::filesystem::path& path);

}  // namespace c30::trace
