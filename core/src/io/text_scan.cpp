// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/io/text_scan.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include <sys/stat.h>

#include "headway/base/diagnostics.hpp"

namespace headway {
namespace {
const char* scan_simple_decimal(const char* p, const char* end, char point, char stop, double& out);
}  // namespace

std::string read_text_file(const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw InputError(path, 0, std::string("cannot open file: ") + std::strerror(errno));
  std::string data;
  struct stat st {};
  if (::fstat(::fileno(f.get()), &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
    data.resize(static_cast<std::size_t>(st.st_size));
    data.resize(std::fread(data.data(), 1, data.size(), f.get()));
  }
  std::array<char, 1 << 16> chunk{};  // the rest: a file that grew, a pipe, a device
  for (std::size_t n = chunk.size(); n == chunk.size() && !std::feof(f.get());) {
    n = std::fread(chunk.data(), 1, chunk.size(), f.get());
    data.append(chunk.data(), n);
  }
  if (std::ferror(f.get())) throw InputError(path, 0, "read error");
  return data;
}

bool LineCursor::next(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  if (pos_ >= next_report_ && progress_) {
    progress_(pos_, text_.size());
    next_report_ = pos_ + every_bytes_;
  }
  const char* begin = text_.data() + pos_;
  const std::size_t remaining = text_.size() - pos_;
  const void* nl = std::memchr(begin, '\n', remaining);
  std::size_t len;
  if (nl) {
    len = static_cast<std::size_t>(static_cast<const char*>(nl) - begin);
    pos_ += len + 1;
    unterminated_ = false;
  } else {
    len = remaining;
    pos_ = text_.size();
    unterminated_ = true;
  }
  if (len > 0 && begin[len - 1] == '\r') --len;
  line = std::string_view(begin, len);
  ++line_number_;
  return true;
}

bool FieldCursor::next(std::string_view& field) {
  if (done_) return false;
  const std::size_t p = rest_.find(sep_);
  if (p == std::string_view::npos) {
    field = rest_;
    done_ = true;
  } else {
    field = rest_.substr(0, p);
    rest_.remove_prefix(p + 1);
  }
  return true;
}

FieldCursor::Simple FieldCursor::next_simple_number(double& out) {
  if (done_) return Simple::no_field;
  const char* begin = rest_.data();
  const char* end = begin + rest_.size();
  const char* stop = scan_simple_decimal(begin, end, '.', sep_, out);
  if (!stop) return Simple::other;
  if (stop == end) {
    rest_ = {};
    done_ = true;
  } else {
    rest_.remove_prefix(static_cast<std::size_t>(stop - begin) + 1);
  }
  return Simple::ok;
}

void reject_utf16(std::string_view text, const std::string& path) {
  const char* which = nullptr;
  if (text.starts_with("\xFF\xFE")) which = "UTF-16 little-endian";
  else if (text.starts_with("\xFE\xFF")) which = "UTF-16 big-endian";
  else if (text.size() >= 8) {  // no BOM: ASCII as UTF-16 has a zero byte in every other place
    const std::size_t n = std::min<std::size_t>(text.size() & ~std::size_t{1}, 512);
    std::size_t zero_even = 0, zero_odd = 0;
    for (std::size_t i = 0; i < n; ++i) (i % 2 ? zero_odd : zero_even) += text[i] == '\0';
    if (zero_odd * 10 >= n / 2 * 9 && zero_even == 0) which = "UTF-16 little-endian";
    else if (zero_even * 10 >= n / 2 * 9 && zero_odd == 0) which = "UTF-16 big-endian";
  }
  if (which) {
    throw InputError(path, 1, std::string("the file is ") + which +
                                  " text; Headway reads UTF-8 (or ASCII): save or export it as UTF-8");
  }
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '"')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '"' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::string to_lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

namespace {

// Clinger's fast path: "[-]digits[.digits]" with at most 15 significant digits is an exact integer
// divided by an exact power of ten, so one correctly rounded division gives the correctly rounded
// result, the same as from_chars. Scans from p to the first `stop` character or `end`; returns where
// it stopped, or nullptr when the text is not such a number (exponents, long mantissas, blanks...),
// which then takes from_chars.
const char* scan_simple_decimal(const char* p, const char* end, char point, char stop, double& out) {
  static constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  bool negative = false;
  if (p < end && (*p == '-' || *p == '+')) negative = *p++ == '-';
  std::uint64_t mantissa = 0;
  int digits = 0, fraction_digits = 0;
  bool any = false, seen_point = false;
  for (; p < end && *p != stop; ++p) {
    const char c = *p;
    if (c >= '0' && c <= '9') {
      any = true;
      if (mantissa == 0 && c == '0' && !seen_point) continue;  // leading zeros
      if (++digits > 15) return nullptr;
      mantissa = mantissa * 10 + static_cast<std::uint64_t>(c - '0');
      if (seen_point) ++fraction_digits;
    } else if (c == point && !seen_point) {
      seen_point = true;
    } else {
      return nullptr;
    }
  }
  if (!any) return nullptr;
  const double v = static_cast<double>(mantissa) / kPow10[fraction_digits];
  out = negative ? -v : v;
  return p;
}

bool parse_simple_decimal(std::string_view s, char point, double& out) {
  const char* end = s.data() + s.size();
  return scan_simple_decimal(s.data(), end, point, '\0', out) == end;
}

}  // namespace

NumberStatus parse_number(std::string_view text, double& out, bool decimal_comma) {
  std::string_view s = trim(text);
  if (s.empty()) return NumberStatus::empty;
  if (parse_simple_decimal(s, '.', out)) return NumberStatus::ok;
  if (decimal_comma && parse_simple_decimal(s, ',', out)) return NumberStatus::ok;
  std::array<char, 64> buf{};
  if (decimal_comma && s.find(',') != std::string_view::npos) {
    if (s.size() >= buf.size()) return NumberStatus::invalid;
    for (std::size_t i = 0; i < s.size(); ++i) buf[i] = s[i] == ',' ? '.' : s[i];
    s = std::string_view(buf.data(), s.size());
  }
  const char* first = s.data();
  if (*first == '+') ++first;  // from_chars does not accept a leading plus
  const char* last = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(first, last, out);
  if (ec != std::errc() || ptr != last) {
    if (ec == std::errc::result_out_of_range) return NumberStatus::not_finite;
    return NumberStatus::invalid;
  }
  if (!std::isfinite(out)) return NumberStatus::not_finite;
  return NumberStatus::ok;
}

std::string describe_number_problem(NumberStatus status, std::string_view text) {
  const std::string shown(trim(text).substr(0, 40));
  switch (status) {
    case NumberStatus::ok: return "ok";
    case NumberStatus::empty: return "empty field where a number is expected";
    case NumberStatus::invalid: return "not a number: '" + shown + "'";
    case NumberStatus::not_finite: return "value is not finite (NaN or Inf): '" + shown + "'";
  }
  return "bad number";
}

}  // namespace headway
