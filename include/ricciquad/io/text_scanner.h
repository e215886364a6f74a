// Line and token scanning of text mesh formats (OBJ, OFF, PLY, STL) on a buffer read at once.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

#include "ricciquad/core/error.h"

namespace rq {

/// Walks a text buffer line by line (LF or CRLF), numbering lines from 1, skipping a leading
/// UTF-8 byte-order mark; optionally drops everything from a '#' to the end of the line
/// (OBJ and OFF comments).
class LineScanner {
 public:
  LineScanner(std::string_view text, bool strip_comments);
  /// Moves to the next line and returns it without its line ending; false at the end of text.
  bool next(std::string_view& line);
  /// Number (from 1) of the line last returned by next().
  int line_number() const { return line_number_; }
  /// Byte offset just past the line last returned by next() (where the following line starts).
  std::size_t offset() const { return offset_; }

 private:
  std::string_view text_;
  std::size_t offset_ = 0;
  int line_number_ = 0;
  bool strip_comments_;
};

/// Splits one line into tokens separated by spaces or tabs.
class TokenScanner {
 public:
  explicit TokenScanner(std::string_view line) : line_(line) {}
  /// Next token; false when the line has none left (inline: the readers' innermost loop).
  bool next(std::string_view& token) {
    while (offset_ < line_.size() && is_separator(line_[offset_])) ++offset_;
    if (offset_ >= line_.size()) return false;
    const std::size_t start = offset_;
    while (offset_ < line_.size() && !is_separator(line_[offset_])) ++offset_;
    token = line_.substr(start, offset_ - start);
    return true;
  }

 private:
  static bool is_separator(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
  std::string_view line_;
  std::size_t offset_ = 0;
};

/// Parses a whole token as a double with std::from_chars (a leading '+' is allowed; "nan",
/// "inf", "infinity" give the non-finite values); false when the token is not a number.
bool parse_double(std::string_view token, double& value);

/// Parses a whole token as a decimal integer (optional sign); false when it is not one.
bool parse_integer(std::string_view token, long long& value);

/// The InputError for a problem on a given line of a text file: "<file> line <n>: <problem>".
InputError error_at_line(const std::string& file, int line, const std::string& problem);

/// Quotes a token for an error message, shortened to 40 bytes when it is long, with every byte
/// outside printable ASCII written as \xNN (a file's escape sequences never reach a terminal).
std::string quoted_token(std::string_view token);

}  // namespace rq
