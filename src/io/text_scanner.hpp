// Line and token scanning shared by the text readers (OBJ, OFF, ascii PLY, ascii STL).
// Works on a string_view of the whole file; numbers are parsed with std::from_chars so that a
// million-face file reads in a fraction of a second.
#pragma once

#include "erlangen/core/error.hpp"

#include <array>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <system_error>

namespace erlangen::io_detail {

[[noreturn]] inline void fail(const std::string& source, long line, const std::string& what) {
  throw InputError(location_prefix(source, line) + what);
}

// A name or token from the file as a message shows it: control bytes become '?' and long ones are
// cut, so that messages stay on one line and short. quote() adds the quotes.
inline std::string printable(std::string_view token) {
  constexpr std::size_t kMax = 40;
  std::string s;
  for (std::size_t i = 0; i < token.size() && i < kMax; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    s += (c < 0x20 || c == 0x7f) ? '?' : char(c);
  }
  if (token.size() > kMax) s += "...";
  return s;
}
inline std::string quote(std::string_view token) {
  std::string s = "'";
  s += printable(token);
  s += '\'';
  return s;
}

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Bytes that never occur in a text mesh file: NUL and the other C0 controls except whitespace.
inline constexpr std::array<bool, 256> kBinaryByte = [] {
  std::array<bool, 256> t{};
  for (int c = 0; c < 0x20; ++c) t[c] = true;
  t['\t'] = t['\n'] = t['\r'] = t['\v'] = t['\f'] = false;
  t[0x7f] = true;
  return t;
}();

// True when [p, p + n) holds a byte of kBinaryByte. Eight bytes at a time: a word without bytes
// below 0x20 or equal to 0x7f (the common case) needs no per-byte look-up.
inline bool has_binary_byte(const char* p, std::size_t n) {
  constexpr std::uint64_t kOnes = ~std::uint64_t(0) / 255, kHigh = kOnes * 0x80;
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, p + i, 8);
    const std::uint64_t below_space = (w - kOnes * 0x20) & ~w & kHigh;
    const std::uint64_t d = w ^ (kOnes * 0x7f);
    const std::uint64_t del = (d - kOnes) & ~d & kHigh;
    if ((below_space | del) == 0) continue;
    for (std::size_t k = i; k < i + 8; ++k)
      if (kBinaryByte[static_cast<unsigned char>(p[k])]) return true;
  }
  for (; i < n; ++i)
    if (kBinaryByte[static_cast<unsigned char>(p[i])]) return true;
  return false;
}

// Splits text into lines (LF or CRLF, last line may lack its newline) and rejects binary bytes.
class LineScanner {
 public:
  LineScanner(std::string_view text, const std::string& source, long first_line = 1)
      : text_(text), source_(source), next_line_(first_line) {}

  // The next line without its line end; false at the end of the text.
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const char* data = text_.data();
    const std::size_t begin = pos_, n = text_.size();
    const void* nl = std::memchr(data + begin, '\n', n - begin);
    const std::size_t i = nl ? std::size_t(static_cast<const char*>(nl) - data) : n;
    if (has_binary_byte(data + begin, i - begin)) fail(source_, next_line_, "binary data in a text file");
    std::size_t end = i;
    if (end > begin && data[end - 1] == '\r') --end;
    line = text_.substr(begin, end - begin);
    pos_ = i < n ? i + 1 : n;
    line_ = next_line_++;
    return true;
  }

  // 1-based number of the line last returned by next().
  long line_number() const { return line_; }
  // Byte offset just past the line last returned (where binary data may start).
  std::size_t offset() const { return pos_; }
  const std::string& source() const { return source_; }

 private:
  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  long next_line_;
  long line_ = 0;
};

// Whitespace-separated tokens of one line.
class Tokens {
 public:
  explicit Tokens(std::string_view line) : line_(line) {}

  // The next token, or an empty view at the end of the line.
  std::string_view next() {
    std::size_t i = pos_;
    while (i < line_.size() && is_space(line_[i])) ++i;
    std::size_t j = i;
    while (j < line_.size() && !is_space(line_[j])) ++j;
    pos_ = j;
    return line_.substr(i, j - i);
  }

  bool at_end() {
    while (pos_ < line_.size() && is_space(line_[pos_])) ++pos_;
    return pos_ >= line_.size();
  }

  // The unread part of the line, without leading whitespace.
  std::string_view rest() {
    at_end();
    return line_.substr(pos_);
  }

 private:
  std::string_view line_;
  std::size_t pos_ = 0;
};

// The first token of a line, or empty for a blank line.
inline std::string_view first_token(std::string_view line) { return Tokens(line).next(); }

// Whole-token parses; false when the token is not (entirely) a number of that kind.
// A leading '+' is accepted because some writers emit it; from_chars does not.
inline bool parse_double(std::string_view token, double& value) {
  if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+') token.remove_prefix(1);
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, value, std::chars_format::general);
  return ec == std::errc() && ptr == end && !token.empty();
}

inline bool parse_integer(std::string_view token, long long& value) {
  if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+') token.remove_prefix(1);
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, value);
  return ec == std::errc() && ptr == end && !token.empty();
}

}  // namespace erlangen::io_detail
