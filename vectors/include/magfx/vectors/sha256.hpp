// SHA-256 (FIPS 180-4) of files and byte streams, for the manifest's integrity hashes. A thin
// wrapper over OpenSSL's EVP digest (hardware SHA extensions where the CPU has them).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace magfx::vectors {

/// Incremental SHA-256. Not copyable; update() any number of times, then hex_digest() once.
class sha256 {
 public:
  sha256();
  ~sha256();
  sha256(const sha256&) = delete;
  sha256& operator=(const sha256&) = delete;
  sha256(sha256&&) noexcept;
  sha256& operator=(sha256&&) noexcept;

  /// Feeds `n` bytes.
  void update(const void* data, std::size_t n);
  void update(std::string_view s) { update(s.data(), s.size()); }
  /// The 32-byte digest; the object must not be updated afterwards.
  std::array<std::uint8_t, 32> digest();
  /// The digest as 64 lower-case hex digits.
  std::string hex_digest();

 private:
  struct impl;
  std::unique_ptr<impl> p_;
};

/// SHA-256 of a byte string, 64 lower-case hex digits.
std::string sha256_hex(std::string_view bytes);
/// SHA-256 of a file's bytes; throws std::runtime_error naming the file if it cannot be read.
std::string sha256_file(const std::string& path);

}  // namespace magfx::vectors
