#include "host/trace/sha256.hpp"

#include <openssl/evp.h>

#include <fstream>
#include <stdexcept>

#include "host/trace/trace.hpp"

namespace c30::trace {
namespace {

// libcrypto fails here only when out of memory or misbuilt: not a trace error.
void check(int ok, const char* what) {
  if (ok != 1) throw std::runtime_error(std::string("OpenSSL SHA-256: ") + what + " failed");
}

}  // namespace

void Sha256::Free::operator()(evp_md_ctx_st* ctx) const { EVP_MD_CTX_free(ctx); }

Sha256::Sha256() : ctx_(EVP_MD_CTX_new()) {
  if (!ctx_) throw std::runtime_error("OpenSSL SHA-256: out of memory");
  check(EVP_DigestInit_ex(ctx_.get(), EVP_sha256(), nullptr), "init");
}

void Sha256::update(const void* data, size_t size) {
  if (size != 0) check(EVP_DigestUpdate(ctx_.get(), data, size), "update");
}

std::array<uint8_t, 32> Sha256::digest() {
  std::array<uint8_t, 32> out{};
  unsigned int n = 0;
  check(EVP_DigestFinal_ex(ctx_.get(), out.data(), &n), "final");
  if (n != out.size()) throw std::runtime_error("OpenSSL SHA-256: digest of unexpected size");
  return out;
}

std::string Sha256::hex() {
  static const char* kDigits = "0123456789abcdef";
  std::string s;
  for (uint8_t b : digest()) {
    s += kDigits[b >> 4];
    s += kDigits[b & 15];
  }
  return s;
}

std::string sha256_hex(std::string_view data) {
  Sha256 h;
  h.update(data);
  return h.hex();
}

std::string sha256_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TraceError(path.string(), 0, "cannot read the file");
  Sha256 h;
  std::array<char, 65536> buf{};
  while (in) {
    in.read(buf.data(), buf.size());
    h.update(buf.data(), static_cast<size_t>(in.gcount()));
  }
  if (in.bad()) throw TraceError(path.string(), 0, "read error");
  return h.hex();
}

}  // namespace c30::trace
