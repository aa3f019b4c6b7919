// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Allocation-free scanning of text logs: lines, separated fields and numbers (std::from_chars).
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace headway {

/// Reads a whole file into memory (one read, sized from the file). Throws InputError naming the file if it cannot be read.
std::string read_text_file(const std::string& path);

/// Told how far a reader has come through its text, every few megabytes: the `done` bytes of
/// `total` before the line about to be read are behind it. May throw to stop the read.
using ReadProgress = std::function<void(std::size_t done, std::size_t total)>;

/// Iterates the lines of a buffer; handles \n and \r\n; counts 1-based line numbers. A UTF-8
/// byte-order mark at the start of the buffer is skipped.
class LineCursor {
 public:
  explicit LineCursor(std::string_view text) : text_(text), pos_(bom_length(text)) {}
  /// With `progress` called about every `every_bytes` of text (and not at all when empty).
  LineCursor(std::string_view text, ReadProgress progress, std::size_t every_bytes = std::size_t{4} << 20)
      : text_(text), pos_(bom_length(text)), progress_(std::move(progress)), every_bytes_(every_bytes),
        next_report_(every_bytes) {}
  /// Next line without its terminator; false at the end.
  bool next(std::string_view& line);
  std::size_t line_number() const { return line_number_; }
  /// True when the line last returned was the final one and had no line terminator.
  bool last_line_unterminated() const { return unterminated_; }

 private:
  static std::size_t bom_length(std::string_view t) { return t.starts_with("\xEF\xBB\xBF") ? 3 : 0; }
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_number_ = 0;
  bool unterminated_ = false;
  ReadProgress progress_;
  std::size_t every_bytes_ = 0, next_report_ = static_cast<std::size_t>(-1);
};

/// Splits a line into fields at a separator character, without copying.
class FieldCursor {
 public:
  FieldCursor(std::string_view line, char separator) : rest_(line), sep_(separator) {}
  /// Next field; false when no field is left.
  bool next(std::string_view& field);
  bool done() const { return done_; }
  /// The next field read as a plain decimal ("[-]digits[.digits]", at most 15 digits) in one pass,
  /// the value parse_number gives. `other` leaves the cursor where it was, for next() and
  /// parse_number (blanks, quotes, exponents, bad text); `no_field` when no field is left.
  enum class Simple { ok, other, no_field };
  Simple next_simple_number(double& out);

 private:
  std::string_view rest_;
  char sep_;
  bool done_ = false;
};

enum class NumberStatus { ok, empty, invalid, not_finite };

/// Parses a decimal number (surrounding blanks and double quotes ignored). With decimal_comma,
/// a ',' is read as the decimal point. NaN and infinities are reported as not_finite.
NumberStatus parse_number(std::string_view text, double& out, bool decimal_comma = false);

/// A short human description of a bad number status for error messages ("not a number: 'abc'").
std::string describe_number_problem(NumberStatus status, std::string_view text);

/// Throws InputError naming the encoding when `text` is UTF-16 (a byte-order mark, or the zero
/// bytes of ASCII written as UTF-16 without one): Headway reads UTF-8 (with or without a BOM).
void reject_utf16(std::string_view text, const std::string& path);

std::string_view trim(std::string_view s);
/// Lower-case ASCII copy.
std::string to_lower(std::string_view s);

}  // namespace headway
