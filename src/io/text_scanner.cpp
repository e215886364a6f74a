// Line and token scanning with std::from_chars: no iostreams, no copies of the buffer.
#include "ricciquad/io/text_scanner.h"

#include <charconv>
#include <cstdlib>
#include <cstring>

namespace rq {

LineScanner::LineScanner(std::string_view text, bool strip_comments)
    : text_(text), strip_comments_(strip_comments) {
  constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";  // some editors start text files with it
  if (text_.substr(0, 3) == kUtf8ByteOrderMark) offset_ = 3;
}

bool LineScanner::next(std::string_view& line) {
  if (offset_ >= text_.size()) return false;
  const char* begin = text_.data() + offset_;
  const std::size_t left = text_.size() - offset_;
  const void* newline = std::memchr(begin, '\n', left);
  const std::size_t length =
      newline ? static_cast<std::size_t>(static_cast<const char*>(newline) - begin) : left;
  offset_ += newline ? length + 1 : length;
  ++line_number_;
  line = std::string_view(begin, length);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  if (strip_comments_) {
    const std::size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
  }
  return true;
}

bool parse_double(std::string_view token, double& value) {
  if (!token.empty() && token.front() == '+') {
    token.remove_prefix(1);
    if (!token.empty() && token.front() == '-') return false;
  }
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value, std::chars_format::general);
  if (result.ptr != end) return false;
  if (result.ec == std::errc::result_out_of_range) {
    // A well-formed number beyond the double range: strtod gives ±inf or the underflowed value.
    const std::string copy(token);
    value = std::strtod(copy.c_str(), nullptr);
    return true;
  }
  return result.ec == std::errc();
}

bool parse_integer(std::string_view token, long long& value) {
  if (!token.empty() && token.front() == '+') {
    token.remove_prefix(1);
    if (!token.empty() && token.front() == '-') return false;
  }
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  return !token.empty() && result.ec == std::errc() && result.ptr == end;
}

InputError error_at_line(const std::string& file, int line, const std::string& problem) {
  return InputError(file + " line " + std::to_string(line) + ": " + problem);
}

std::string quoted_token(std::string_view token) {
  constexpr std::size_t kMaxShown = 40;
  const std::string_view shown = token.substr(0, kMaxShown);
  std::string out = "'";
  for (const char ch : shown) {
    const auto byte = static_cast<unsigned char>(ch);
    if (byte >= 0x20 && byte < 0x7f) {
      out += ch;
    } else {   // control and non-ASCII bytes: a terminal must not interpret what a file says
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[byte >> 4];
      out += hex[byte & 15];
    }
  }
  return out + (token.size() > kMaxShown ? "...'" : "'");
}

}  // namespace rq
