// CRC-32 of the hardware link (docs/hw_protocol.md): the IEEE 802.3 / zlib / PNG polynomial,
// reflected (0xEDB88320), initial value 0xFFFFFFFF, final XOR 0xFFFFFFFF. Our own table-driven
// implementation; the check value of the ASCII string "123456789" is 0xCBF43926.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace hector::hw {

/// CRC-32 (IEEE 802.3) of `bytes`. No allocation, no locks (the table is a compile-time
/// constant).
std::uint32_t Crc32(std::span<const std::uint8_t> bytes);

/// Continues a CRC-32 over more bytes: Crc32Update(Crc32Update(kCrc32Init, a), b) followed
/// by Crc32Final equals Crc32 of a then b.
inline constexpr std::uint32_t kCrc32Init = 0xFFFFFFFFu;
/// Adds `bytes` to the running register `crc` (before the final XOR).
std::uint32_t Crc32Update(std::uint32_t crc, std::span<const std::uint8_t> bytes);
/// The final XOR of a running register.
constexpr std::uint32_t Crc32Final(std::uint32_t crc) { return crc ^ 0xFFFFFFFFu; }

}  // namespace hector::hw
