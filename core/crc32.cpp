// CRC-32 (W3C PNG specification section 5.5, RFC 1952 section 8), table-driven one byte at a time:
// image headers and test PNGs are small, so slicing-by-8 would be speed nobody needs.
#include "core/crc32.h"

#include <array>

namespace jt {
namespace {

constexpr std::array<std::uint32_t, 256> make_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[n] = c;
  }
  return table;
}

constexpr std::array<std::uint32_t, 256> kTable = make_table();

}  // namespace

std::uint32_t crc32(std::string_view bytes, std::uint32_t crc) {
  // The stored value is the complement of the running register; undoing it first is what lets a
  // finished CRC be continued.
  std::uint32_t c = crc ^ 0xFFFFFFFFu;
  for (const char ch : bytes) c = kTable[(c ^ static_cast<unsigned char>(ch)) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

}  // namespace jt
