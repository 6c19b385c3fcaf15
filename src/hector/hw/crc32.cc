#include "hector/hw/crc32.h"

#include <array>

namespace hector::hw {
namespace {

// reflected polynomial of x^32 + x^26 + x^23 + ... + x + 1 (IEEE 802.3)
constexpr std::uint32_t kPolynomialReflected = 0xEDB88320u;

// table[b] = the register after shifting byte b through 8 reflected steps
constexpr std::array<std::uint32_t, 256> MakeTable() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t b = 0; b < 256; ++b) {
    std::uint32_t r = b;
    for (int bit = 0; bit < 8; ++bit) {
      r = (r & 1u) ? (r >> 1) ^ kPolynomialReflected : r >> 1;
    }
    table[b] = r;
  }
  return table;
}

constexpr std::array<std::uint32_t, 256> kTable = MakeTable();

}  // namespace

std::uint32_t Crc32Update(std::uint32_t crc, std::span<const std::uint8_t> bytes) {
  for (const std::uint8_t byte : bytes) {
    crc = kTable[(crc ^ byte) & 0xFFu] ^ (crc >> 8);
  }
  return crc;
}

std::uint32_t Crc32(std::span<const std::uint8_t> bytes) {
  return Crc32Final(Crc32Update(kCrc32Init, bytes));
}

}  // namespace hector::hw
