// SHA-256 (FIPS 180-4), for the firmware image and log hashes in a trace's
// sidecar. Incremental: update() as bytes are written, hex() at the end.
// OpenSSL's libcrypto computes it (docs/architecture.md, "Dependencies"):
// the field's implementation, with the CPU's SHA instructions where present.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

struct evp_md_ctx_st;  // OpenSSL's EVP_MD_CTX (kept out of this header)

namespace c30::trace {

class Sha256 {
 public:
  Sha256();
  void update(const void* data, size_t size);
  void update(std::string_view s) { update(s.data(), s.size()); }
  std::array<uint8_t, 32> digest();  // finishes; the object must not be updated afterwards
  std::string hex();                 // digest() as 64 lowercase hex digits

 private:
  struct Free {
    void operator()(evp_md_ctx_st* ctx) const;
  };
  std::unique_ptr<evp_md_ctx_st, Free> ctx_;
};

std::string sha256_hex(std::string_view data);
// Hash of a file's bytes; throws TraceError if it cannot be read.
std::string sha256_file(const std::filesystem::path& path);

}  // namespace c30::trace
