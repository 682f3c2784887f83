// SHA-256 against the FIPS 180-4 / NIST example vectors, incremental and file hashing.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "magfx/vectors/sha256.hpp"

namespace {

using magfx::vectors::sha256;
using magfx::vectors::sha256_hex;

TEST(Sha256, matches_fips_180_4_short_messages) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, matches_fips_180_4_million_a_fed_in_pieces) {
  sha256 h;
  const std::string chunk(1000, 'a');
  for (int i = 0; i < 1000; ++i) h.update(chunk);
  EXPECT_EQ(h.hex_digest(), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, file_hash_equals_hash_of_its_bytes_and_changes_with_one_bit) {
  const auto path = (std::filesystem::temp_directory_path() / "magfx_sha256_test.bin").string();
  std::string bytes;
  for (int i = 0; i < 3000; ++i) bytes += static_cast<char>(i * 7);
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fwrite(bytes.data(), 1, bytes.size(), f);
    std::fclose(f);
  }
  EXPECT_EQ(magfx::vectors::sha256_file(path), sha256_hex(bytes));
  bytes[1234] = static_cast<char>(bytes[1234] ^ 0x10);
  EXPECT_NE(magfx::vectors::sha256_file(path), sha256_hex(bytes));
  std::filesystem::remove(path);
  EXPECT_THROW((void)magfx::vectors::sha256_file(path), std::runtime_error);
}

}  // namespace
