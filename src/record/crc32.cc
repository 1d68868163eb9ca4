#include "record/crc32.h"

#include <array>

namespace alphred::record {
namespace {

// Slicing-by-8 (Kounavis & Berry): table k maps a byte to its CRC contribution k bytes
// further on, so 8 bytes cost 8 look-ups and no per-bit work. The chunk and data-section
// CRCs run over every byte of a log (tens of MB for a 20 s run), where byte-at-a-time took
// a sizeable share of writing it.
using Tables = std::array<std::array<std::uint32_t, 256>, 8>;

constexpr Tables MakeTables() {
  Tables t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? (0xEDB88320u ^ (c >> 1)) : (c >> 1);
    t[0][i] = c;
  }
  for (std::uint32_t i = 0; i < 256; ++i) {
    for (int k = 1; k < 8; ++k) t[k][i] = (t[k - 1][i] >> 8) ^ t[0][t[k - 1][i] & 0xFFu];
  }
  return t;
}
constexpr Tables kTables = MakeTables();

}  // namespace

std::uint32_t Crc32Update(std::uint32_t state, const void* data, std::size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  const auto& t = kTables;
  for (; size >= 8; size -= 8, p += 8) {
    // Little-endian byte order of the reflected CRC: the state folds into the first 4 bytes.
    const std::uint32_t lo = state ^ (std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 |
                                      std::uint32_t{p[3]} << 24);
    state = t[7][lo & 0xFFu] ^ t[6][(lo >> 8) & 0xFFu] ^ t[5][(lo >> 16) & 0xFFu] ^ t[4][lo >> 24] ^ t[3][p[4]] ^
            t[2][p[5]] ^ t[1][p[6]] ^ t[0][p[7]];
  }
  for (; size > 0; --size, ++p) state = t[0][(state ^ *p) & 0xFFu] ^ (state >> 8);
  return state;
}

}  // namespace alphred::record
