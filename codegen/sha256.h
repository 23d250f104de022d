#pragma once
// SHA-256 (NIST FIPS 180-4, section 6.2), for the provenance hash of generated headers: the
// banner and kSourceHash carry the SHA-256 of the resolved input, never a clock (docs/style.md).
// Tested with the FIPS 180-4 / NIST CSRC example vectors (tests/codegen/sha256_test.cc).

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace ftc::codegen {

class Sha256 {
 public:
  Sha256();
  void Update(std::string_view data);
  // The 32-byte digest; the object must not be updated afterwards.
  std::array<std::uint8_t, 32> Finish();

 private:
  void Compress(const std::uint8_t* block);

  std::array<std::uint32_t, 8> h_;
  std::array<std::uint8_t, 64> buffer_{};
  std::size_t buffered_ = 0;
  std::uint64_t length_ = 0;  // bytes
  bool finished_ = false;
};

// Lower-case hex of SHA-256(data), 64 characters.
std::string Sha256Hex(std::string_view data);

}  // namespace ftc::codegen
