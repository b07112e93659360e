// CRC-32 as PNG (W3C PNG specification, 3rd edition, section 5.5 and annex D) and zlib/gzip
// (RFC 1952 section 8) define it: reflected polynomial 0xEDB88320, initial value and final XOR
// 0xFFFFFFFF. Shared by the image-header reader, which checks PNG chunk CRCs, and the PNG writer the
// tests use, so both sides agree on one implementation.
#pragma once

#include <cstdint>
#include <string_view>

namespace jt {

// The CRC-32 of `bytes`. Passing a previous result as `crc` continues it, so
// crc32(b, crc32(a)) == crc32(a + b): a PNG chunk's CRC covers its type and data, which callers may
// hold apart.
std::uint32_t crc32(std::string_view bytes, std::uint32_t crc = 0);

}  // namespace jt
