#include "core/text_scan.h"

#include "core/mesh_io.h"

namespace jt::detail {

std::string quote_token(std::string_view token) {
  constexpr std::size_t kMax = 24;
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < kMax; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (token.size() > kMax) out += "...";
  return out + "'";
}

void TextCursor::fail(const std::string& message) const {
  throw MeshIoError(name_ + ": line " + std::to_string(line_) + ": " + message);
}

void TextCursor::expected(const std::string& what) {
  skip_blanks();
  std::string found;
  if (at_end())
    found = "end of file";
  else if (*p_ == '\n')
    found = "end of line";
  else
    found = quote_token(token());
  fail("expected " + what + ", found " + found);
}

}  // namespace jt::detail
