#include "hector/hw/crc32.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <string_view>
#include <vector>

namespace hector::hw {
namespace {

std::span<const std::uint8_t> Bytes(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

// bit-by-bit reference of the same CRC (no table), to check the table against
std::uint32_t BitwiseCrc32(std::span<const std::uint8_t> bytes) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (const std::uint8_t byte : bytes) {
    crc ^= byte;
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

TEST(Crc32Test, CheckValueOf123456789) { EXPECT_EQ(Crc32(Bytes("123456789")), 0xCBF43926u); }

TEST(Crc32Test, KnownValues) {
  EXPECT_EQ(Crc32(Bytes("")), 0x00000000u);
  EXPECT_EQ(Crc32(Bytes("a")), 0xE8B7BE43u);
  EXPECT_EQ(Crc32(Bytes("The quick brown fox jumps over the lazy dog")), 0x414FA339u);
}

TEST(Crc32Test, TableMatchesBitwiseDefinitionOnRandomData) {
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<std::uint8_t> data(static_cast<std::size_t>(trial * 7));
    for (std::uint8_t& b : data) b = static_cast<std::uint8_t>(byte(rng));
    EXPECT_EQ(Crc32(data), BitwiseCrc32(data)) << "length " << data.size();
  }
}

TEST(Crc32Test, IncrementalEqualsWhole) {
  const std::string_view text = "hector hardware link, crc over header and payload";
  const auto all = Bytes(text);
  for (std::size_t split = 0; split <= all.size(); ++split) {
    const std::uint32_t running = Crc32Update(kCrc32Init, all.first(split));
    EXPECT_EQ(Crc32Final(Crc32Update(running, all.subspan(split))), Crc32(all));
  }
}

TEST(Crc32Test, DetectsEverySingleBitFlip) {
  std::array<std::uint8_t, 64> data{};
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<std::uint8_t>(i * 37);
  const std::uint32_t good = Crc32(data);
  for (std::size_t i = 0; i < data.size(); ++i) {
    for (int bit = 0; bit < 8; ++bit) {
      data[i] ^= static_cast<std::uint8_t>(1u << bit);
      EXPECT_NE(Crc32(data), good);
      data[i] ^= static_cast<std::uint8_t>(1u << bit);
    }
  }
}

}  // namespace
}  // namespace hector::hw
