// CRC-32 as MCAP uses it (the MCAP specification's "CRC32": the ISO-HDLC / zlib / PNG CRC):
// reflected polynomial 0xEDB88320, initial value 0xFFFFFFFF, final XOR 0xFFFFFFFF.
// Check value: Crc32("123456789") = 0xCBF43926.
// Incremental: Crc32Final(Crc32Update(Crc32Init(), a) then b) = Crc32(a + b).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace alphred::record {

inline constexpr std::uint32_t Crc32Init() { return 0xFFFFFFFFu; }
std::uint32_t Crc32Update(std::uint32_t state, const void* data, std::size_t size);
inline constexpr std::uint32_t Crc32Final(std::uint32_t state) { return state ^ 0xFFFFFFFFu; }

inline std::uint32_t Crc32(std::string_view bytes) {
  return Crc32Final(Crc32Update(Crc32Init(), bytes.data(), bytes.size()));
}

}  // namespace alphred::record
