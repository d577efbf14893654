#pragma once
/// SHA-256 (FIPS 180-4), for the batch manifest: what each output was made from and
/// what it holds. Small and dependency-free; not constant-time (no secrets here).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace skyleaf {

/// Incremental SHA-256: update() any number of times, then hex_digest() once.
class Sha256 {
 public:
  Sha256();
  void update(const void* data, std::size_t bytes);
  /// The 64 lowercase hex digits of the digest. Finishes the hash: no update() after.
  std::string hex_digest();

 private:
  void block(const uint8_t* p);
  std::array<uint32_t, 8> h_;
  std::array<uint8_t, 64> buffer_{};
  std::size_t buffered_ = 0;
  uint64_t total_bytes_ = 0;
};

/// SHA-256 of a byte string, hex.
std::string sha256_hex(const std::string& bytes);

/// Size and SHA-256 of a file's contents.
struct FileDigest {
  uint64_t bytes = 0;
  std::string sha256;  ///< hex
};

/// Reads the file in blocks. Throws IoError if it cannot be opened or read.
FileDigest digest_file(const std::string& path);

}  // namespace skyleaf
