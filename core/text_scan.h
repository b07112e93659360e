// A cursor over the bytes of a text mesh file (OBJ, OFF, ASCII PLY/STL). It walks a buffer that
// holds the whole file, so parsing a line allocates nothing, and it counts lines for the messages.
#pragma once

#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>

namespace jt::detail {

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// A token quoted for an error message: short and printable, so the message stays one line.
std::string quote_token(std::string_view token);

class TextCursor {
 public:
  TextCursor(std::string_view text, const std::string& name)
      : p_(text.data()), end_(text.data() + text.size()), name_(name) {}

  bool at_end() const { return p_ >= end_; }
  std::size_t line() const { return line_; }
  const std::string& name() const { return name_; }

  // Skips spaces and tabs (and a stray CR) but not the newline.
  void skip_blanks() {
    while (p_ < end_ && is_blank(*p_)) ++p_;
  }
  bool at_eol() {
    skip_blanks();
    return p_ >= end_ || *p_ == '\n' || *p_ == '#';
  }
  // Moves past the rest of the current line, including its newline.
  void next_line() {
    while (p_ < end_ && *p_ != '\n') ++p_;
    if (p_ < end_) {
      ++p_;
      ++line_;
    }
  }
  // Skips whitespace including newlines and '#' comments (OFF and ASCII STL are free-form).
  void skip_space_and_comments() {
    while (p_ < end_) {
      if (*p_ == '\n') {
        ++line_;
        ++p_;
      } else if (is_blank(*p_)) {
        ++p_;
      } else if (*p_ == '#') {
        while (p_ < end_ && *p_ != '\n') ++p_;
      } else {
        break;
      }
    }
  }
  // Skips all whitespace including newlines (ASCII PLY values are free-form).
  void skip_space() {
    while (p_ < end_ && (is_blank(*p_) || *p_ == '\n')) {
      if (*p_ == '\n') ++line_;
      ++p_;
    }
  }
  // The next run of non-blank characters on this line (empty at end of line).
  std::string_view token() {
    skip_blanks();
    const char* start = p_;
    while (p_ < end_ && !is_blank(*p_) && *p_ != '\n') ++p_;
    return std::string_view(start, static_cast<std::size_t>(p_ - start));
  }
  const char* pos() const { return p_; }
  void set_pos(const char* p) { p_ = p; }
  const char* end() const { return end_; }

  // Parses a number at the cursor (after blanks). False, cursor unchanged, when there is none.
  bool read_double(double& out) { return read_number(out); }
  bool read_int(std::int64_t& out) { return read_number(out); }

  // Throws MeshIoError "name: line N: message".
  [[noreturn]] void fail(const std::string& message) const;
  // fail() with "expected <what>, found <next token or end of line/file>".
  [[noreturn]] void expected(const std::string& what);

 private:
  // from_chars does not accept a leading '+', which real files use; the token must end after it.
  template <typename T>
  bool read_number(T& out) {
    skip_blanks();
    const char* s = p_;
    if (s < end_ && *s == '+') ++s;
    auto [ptr, ec] = std::from_chars(s, end_, out);
    if (ec != std::errc() || !ends_token(ptr)) return false;
    p_ = ptr;
    return true;
  }

  bool ends_token(const char* ptr) const {
    return ptr >= end_ || is_blank(*ptr) || *ptr == '\n' || *ptr == '#';
  }

  const char* p_;
  const char* end_;
  std::size_t line_ = 1;
  const std::string& name_;
};

}  // namespace jt::detail
