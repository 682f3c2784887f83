// SHA-256 through OpenSSL's EVP interface (the low-level SHA256_* calls are deprecated in 3.0).
#include "magfx/vectors/sha256.hpp"

#include <openssl/evp.h>

#include <cstdio>
#include <stdexcept>
#include <vector>

namespace magfx::vectors {

struct sha256::impl {
  EVP_MD_CTX* ctx = nullptr;
  ~impl() { EVP_MD_CTX_free(ctx); }
};

sha256::sha256() : p_(std::make_unique<impl>()) {
  p_->ctx = EVP_MD_CTX_new();
  if (p_->ctx == nullptr || EVP_DigestInit_ex(p_->ctx, EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("sha256: OpenSSL EVP_DigestInit_ex failed");
}
sha256::~sha256() = default;
sha256::sha256(sha256&&) noexcept = default;
sha256& sha256::operator=(sha256&&) noexcept = default;

void sha256::update(const void* data, std::size_t n) {
  if (n != 0 && EVP_DigestUpdate(p_->ctx, data, n) != 1)
    throw std::runtime_error("sha256: OpenSSL EVP_DigestUpdate failed");
}

std::array<std::uint8_t, 32> sha256::digest() {
  std::array<std::uint8_t, 32> out{};
  unsigned len = 0;
  if (EVP_DigestFinal_ex(p_->ctx, out.data(), &len) != 1 || len != out.size())
    throw std::runtime_error("sha256: OpenSSL EVP_DigestFinal_ex failed");
  return out;
}

std::string sha256::hex_digest() {
  static constexpr char digits[] = "0123456789abcdef";
  std::string s;
  for (const std::uint8_t b : digest()) {
    s += digits[b >> 4];
    s += digits[b & 15];
  }
  return s;
}

std::string sha256_hex(std::string_view bytes) {
  sha256 h;
  h.update(bytes);
  return h.hex_digest();
}

std::string sha256_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw std::runtime_error(path + ": cannot open for reading");
  sha256 h;
  std::vector<char> buf(1 << 20);
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) h.update(buf.data(), n);
  const bool bad = std::ferror(f) != 0;
  std::fclose(f);
  if (bad) throw std::runtime_error(path + ": read error");
  return h.hex_digest();
}

}  // namespace magfx::vectors
