#pragma once
// Internal to src/io: a fast, bounds-checked scanner over a whole file held in memory.
// Numbers are parsed with std::from_chars (no iostream, no locale); every failure throws
// funsheet::Error "<file>: line N: <what>". Nothing here reads past the buffer's end, so the
// readers built on it cannot crash or hang on any input (they are fuzzed: src/io/fuzz/).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "mesh/hex_mesh.hpp"

namespace funsheet::io::detail {

/// a * b for counts read from a file (both >= 0), saturating instead of overflowing: the
/// result then fails Scanner::check_count.
inline int64_t count_product(int64_t a, int64_t b) {
  if (a < 0 || b < 0) return -1;
  if (b != 0 && a > INT64_MAX / b) return INT64_MAX;
  return a * b;
}

/// The bytes of one file and the name used in messages.
struct Text {
  std::string_view bytes;
  std::string name;

  /// 1-based line number of a position (computed only when an error is reported).
  size_t line_of(const char* pos) const {
    size_t line = 1;
    for (const char* q = bytes.data(); q < pos && q < bytes.data() + bytes.size(); ++q)
      line += (*q == '\n');
    return line;
  }
  [[noreturn]] void fail(const std::string& what) const { throw Error(name + ": " + what); }
  [[noreturn]] void fail_at(const char* pos, const std::string& what) const {
    throw Error(name + ": line " + std::to_string(line_of(pos)) + ": " + what);
  }
};

/// Shows a token in a message: at most 40 printable characters, quoted.
inline std::string quoted(std::string_view tok) {
  std::string s = "'";
  for (char c : tok.substr(0, 40)) s += (c >= 32 && c < 127) ? c : '?';
  if (tok.size() > 40) s += "...";
  return s + "'";
}

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }
inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

inline bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = char(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = char(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

class Scanner {
 public:
  explicit Scanner(const Text& t) : t_(t), p_(t.bytes.data()), end_(t.bytes.data() + t.bytes.size()) {}

  /// Characters starting a comment that runs to the end of the line (0: none).
  char comment = 0;

  const Text& text() const { return t_; }
  const char* pos() const { return p_; }
  void set_pos(const char* p) { p_ = p; }
  size_t remaining() const { return static_cast<size_t>(end_ - p_); }
  [[noreturn]] void fail(const std::string& what) const { t_.fail_at(p_, what); }

  void skip_ws() {
    for (;;) {
      while (p_ < end_ && is_space(*p_)) ++p_;
      if (comment && p_ < end_ && *p_ == comment) {
        while (p_ < end_ && *p_ != '\n') ++p_;
        continue;
      }
      return;
    }
  }
  bool at_end() {
    skip_ws();
    return p_ == end_;
  }
  /// The next whitespace-delimited token (empty at the end of the file).
  std::string_view token() {
    skip_ws();
    const char* b = p_;
    while (p_ < end_ && !is_space(*p_) && !(comment && *p_ == comment)) ++p_;
    return {b, static_cast<size_t>(p_ - b)};
  }
  std::string_view peek_token() {
    const char* save = p_;
    std::string_view tok = token();
    p_ = save;
    return tok;
  }
  /// The rest of the current line (without the newline), and moves past the newline.
  std::string_view line() {
    const char* b = p_;
    while (p_ < end_ && *p_ != '\n') ++p_;
    std::string_view l{b, static_cast<size_t>(p_ - b)};
    if (p_ < end_) ++p_;
    while (!l.empty() && (l.back() == '\r' || is_blank(l.back()))) l.remove_suffix(1);
    return l;
  }
  void skip_line() {
    while (p_ < end_ && *p_ != '\n') ++p_;
    if (p_ < end_) ++p_;
  }

  int64_t integer(const char* what) {
    skip_ws();
    int64_t v = 0;
    if (!parse_int(v)) bad_number(what);
    return v;
  }
  double real(const char* what) {
    skip_ws();
    double v = 0;
    if (!parse_real(v)) bad_number(what);
    return v;
  }
  /// An integer on the current line: false (and stays at the newline) when the line ends.
  bool line_integer(int64_t& v, const char* what) {
    while (p_ < end_ && is_blank(*p_)) ++p_;
    if (p_ == end_ || *p_ == '\n') return false;
    if (!parse_int(v)) bad_number(what);
    return true;
  }
  /// A real on the current line; fails when the line ends first.
  double line_real(const char* what) {
    while (p_ < end_ && is_blank(*p_)) ++p_;
    if (p_ == end_ || *p_ == '\n') fail(std::string("line ends before ") + what);
    double v = 0;
    if (!parse_real(v)) bad_number(what);
    return v;
  }

  /// n raw bytes at the current position (binary data); fails when fewer remain.
  const char* take_bytes(size_t n, const std::string& what) {
    if (remaining() < n)
      fail("file ends inside " + what + " (" + std::to_string(n) + " bytes needed, " +
           std::to_string(remaining()) + " left): truncated file or wrong count");
    const char* b = p_;
    p_ += n;
    return b;
  }

  /// Fails unless `count` records of at least `min_bytes` bytes each can still fit in the
  /// file: a count larger than the file could hold is a wrong (or absurd) count, and must be
  /// rejected before anything is allocated for it.
  void check_count(int64_t count, size_t min_bytes, const std::string& what) {
    if (count < 0) fail("negative count " + std::to_string(count) + " of " + what);
    if (count > INT32_MAX)
      fail("count " + std::to_string(count) + " of " + what + " exceeds the supported maximum " +
           std::to_string(INT32_MAX));
    if (static_cast<uint64_t>(count) * min_bytes > remaining() + 1)
      fail("declares " + std::to_string(count) + " " + what + " but only " +
           std::to_string(remaining()) + " bytes follow: wrong count or truncated file");
  }

 private:
  bool parse_int(int64_t& v) {
    const char* b = p_;
    if (b < end_ && *b == '+') ++b;
    // Fast path: up to 18 decimal digits (no overflow possible), then a delimiter.
    {
      const char* q = b;
      bool neg = q < end_ && *q == '-';
      q += neg;
      const char* d = q;
      uint64_t x = 0;
      while (q < end_ && q - d < 18 && static_cast<unsigned char>(*q - '0') < 10) x = 10 * x + uint64_t(*q++ - '0');
      if (q > d && (q == end_ || is_space(*q) || (comment && *q == comment))) {
        v = neg ? -static_cast<int64_t>(x) : static_cast<int64_t>(x);
        p_ = q;
        return true;
      }
    }
    auto [q, ec] = std::from_chars(b, end_, v);
    if (ec != std::errc() || (q < end_ && !is_space(*q) && !(comment && *q == comment))) return false;
    p_ = q;
    return true;
  }
  bool parse_real(double& v) {
    const char* b = p_;
    if (b < end_ && *b == '+') ++b;
    auto [q, ec] = std::from_chars(b, end_, v);
    if (ec == std::errc::result_out_of_range) {
      // Under- or overflow (1e-400, 1e400): let strtod decide (0 or +-HUGE_VAL; the reader
      // then rejects a non-finite coordinate).
      char buf[64] = {};
      std::memcpy(buf, b, std::min<size_t>(63, static_cast<size_t>(q - b)));
      v = std::strtod(buf, nullptr);
    } else if (ec != std::errc()) {
      return false;
    }
    if (q < end_ && !is_space(*q) && !(comment && *q == comment)) return false;
    p_ = q;
    return true;
  }
  [[noreturn]] void bad_number(const char* what) {
    if (p_ == end_) fail(std::string("file ends while reading ") + what + ": truncated file or wrong count");
    const char* b = p_;
    const char* e = b;
    while (e < end_ && !is_space(*e)) ++e;
    std::string_view tok{b, static_cast<size_t>(e - b)};
    // A section keyword where a number was due (CELL_TYPES, $EndNodes, Hexahedra...).
    bool keyword = tok[0] == '$' || (tok.size() >= 3 && tok[0] >= 'A' && tok[0] <= 'Z' && !iequals(tok, "nan") &&
                                     !iequals(tok, "inf") && !iequals(tok, "infinity"));
    fail(std::string("expected ") + what + ", found " + quoted(tok) +
         (keyword ? " (a count is wrong or the file is truncated)" : ""));
  }

  const Text& t_;
  const char* p_;
  const char* end_;
};

}  // namespace funsheet::io::detail
