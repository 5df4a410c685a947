// SHA-256 (FIPS 180-4) of bytes in memory or of a file: the identity of a batch's resolved configs
// and of files whose bytes decide results.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace battswarm {

class Sha256 {
 public:
  Sha256();
  void add(std::string_view bytes);
  std::string hex();  // finishes; the object is spent afterwards

 private:
  void block(const unsigned char* p);
  std::array<uint32_t, 8> h_;
  std::array<unsigned char, 64> buf_{};
  size_t used_ = 0;
  uint64_t length_ = 0;  // bytes added
};

std::string sha256_hex(std::string_view bytes);
// Throws std::runtime_error naming the file when it cannot be read.
std::string sha256_file_hex(const std::filesystem::path& file);

}  // namespace battswarm
