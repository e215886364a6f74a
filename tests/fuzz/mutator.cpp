// The edits of Mutator, each a few lines on the input string.
#include "mutator.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <iterator>

namespace rq::fuzz {
namespace {

/// Number texts at the edges of what readers parse: type limits, overflow, underflow, NaN, inf,
/// and almost-numbers.
const char* const kNumberTexts[] = {
    "0", "-0", "1", "-1", "2", "3", "4", "255", "256", "65535", "65536", "2147483647", "2147483648",
    "-2147483648", "-2147483649", "4294967295", "4294967296", "9223372036854775807", "9223372036854775808",
    "-9223372036854775809", "18446744073709551616", "99999999999999999999999999", "1e308",
    "1.7976931348623157e308", "1e309", "-1e309", "4.9e-324", "1e-320", "1e-400", "1e999999999", "nan", "NaN",
    "-nan", "inf", "-inf", "+inf", "infinity", "0.5", "-0.5", "1e", "1e+", ".", "-", "+", "+-1", "0x1p3", "1,5",
    "00000000000000000001"};

/// Binary words at type limits, and the float and double NaN and infinity bit patterns.
const unsigned long long kInterestingWords[] = {
    0, 1, 2, 3, 4, 0x7f, 0x80, 0xff, 0x100, 0x7fff, 0x8000, 0xffff, 0x10000, 0x7fffffff, 0x80000000,
    0xffffffff, 0x7fc00000, 0x7f800000, 0xff800000, 0x7ff8000000000000, 0x7ff0000000000000,
    0x8000000000000000, 0xffffffffffffffff};

std::string random_number_text(Random& random) {
  char buffer[64];
  switch (random.below(3)) {
    case 0:
      return kNumberTexts[random.below(std::size(kNumberTexts))];
    case 1: {
      const unsigned long long magnitude = random.next() >> random.below(64);
      std::snprintf(buffer, sizeof buffer, "%s%llu", random.one_in(3) ? "-" : "", magnitude);
      return buffer;
    }
    default: {
      const double mantissa = static_cast<double>(random.next() >> 11) / 9007199254740992.0;
      const int exponent = static_cast<int>(random.below(661)) - 330;
      std::snprintf(buffer, sizeof buffer, "%s%.17ge%d", random.one_in(3) ? "-" : "", mantissa, exponent);
      return buffer;
    }
  }
}

bool is_token_byte(char c) { return !std::strchr(" \t\r\n\f\v[]{},:\"", c) || c == '\0'; }

/// [begin, end) of the line holding byte `at`, its newline included.
std::pair<std::size_t, std::size_t> line_around(const std::string& s, std::size_t at) {
  const std::size_t newline_before = at == 0 ? std::string::npos : s.rfind('\n', at - 1);
  const std::size_t begin = newline_before == std::string::npos ? 0 : newline_before + 1;
  const std::size_t newline = s.find('\n', at);
  return {begin, newline == std::string::npos ? s.size() : newline + 1};
}

/// Where a line starts, chosen at random (or the end of the input).
std::size_t random_line_start(const std::string& s, Random& random) {
  const std::size_t at = random.below(s.size() + 1);
  return at == s.size() ? at : line_around(s, at).first;
}

}  // namespace

std::string Mutator::mutate(std::string input, const std::string& other, Random& random) const {
  const std::size_t edits = 1 + random.below(1 + random.below(4));   // half of the inputs get one edit
  for (std::size_t i = 0; i < edits; ++i) {
    edit_once(input, other, random);
    if (input.size() > kMaxInputBytes) input.resize(kMaxInputBytes);
  }
  return input;
}

void Mutator::edit_once(std::string& s, const std::string& other, Random& random) const {
  const std::size_t at = random.below(s.size() + 1);   // a position, s.size() included
  const auto text = [&]() {
    return dictionary_.empty() || random.one_in(2) ? random_number_text(random)
                                                   : dictionary_[random.below(dictionary_.size())];
  };
  switch (random.below(13)) {
    case 0:   // flip one bit
      if (at < s.size()) s[at] = static_cast<char>(s[at] ^ (1 << random.below(8)));
      break;
    case 1:   // one random byte
      if (at < s.size()) s[at] = static_cast<char>(random.next());
      break;
    case 2: {   // a 1-, 2-, 4- or 8-byte boundary value in either byte order (binary counts and values)
      const std::size_t width = std::size_t{1} << random.below(4);
      if (s.size() < width) break;
      const std::size_t offset = random.below(s.size() - width + 1);
      unsigned long long word = kInterestingWords[random.below(std::size(kInterestingWords))];
      if (random.one_in(4)) word = random.one_in(2) ? word + 1 : word - 1;   // just past the limit
      const bool big_endian = random.one_in(2);
      for (std::size_t k = 0; k < width; ++k)
        s[offset + (big_endian ? width - 1 - k : k)] = static_cast<char>(word >> (8 * k));
      break;
    }
    case 3:   // truncate
      s.resize(at);
      break;
    case 4:   // erase a range
      if (at < s.size()) s.erase(at, 1 + random.below(std::min(s.size() - at, 1 + s.size() / 4)));
      break;
    case 5: {   // insert random bytes
      std::string bytes(1 + random.below(16), '\0');
      for (char& c : bytes) c = static_cast<char>(random.next());
      s.insert(at, bytes);
      break;
    }
    case 6: {   // insert a word or a number, alone or between separators
      static const char* const separators[] = {"", " ", "\n", "\t"};
      const char* separator = separators[random.below(std::size(separators))];
      s.insert(at, separator + text() + separator);
      break;
    }
    case 7: {   // replace a whole token (a count, a coordinate, a keyword, a header field)
      std::size_t begin = at;
      while (begin < s.size() && !is_token_byte(s[begin])) ++begin;
      while (begin > 0 && is_token_byte(s[begin - 1])) --begin;
      std::size_t end = begin;
      while (end < s.size() && is_token_byte(s[end])) ++end;
      s.replace(begin, end - begin, text());
      break;
    }
    case 8: {   // duplicate a line elsewhere
      if (s.empty()) break;
      const auto [begin, end] = line_around(s, std::min(at, s.size() - 1));
      const std::string line = s.substr(begin, end - begin);
      s.insert(random_line_start(s, random), line);
      break;
    }
    case 9: {   // delete a line
      if (s.empty()) break;
      const auto [begin, end] = line_around(s, std::min(at, s.size() - 1));
      s.erase(begin, end - begin);
      break;
    }
    case 10: {   // move a line
      if (s.empty()) break;
      const auto [begin, end] = line_around(s, std::min(at, s.size() - 1));
      const std::string line = s.substr(begin, end - begin);
      s.erase(begin, end - begin);
      s.insert(random_line_start(s, random), line);
      break;
    }
    case 11: {   // repeat a short range many times (long lines, deep JSON nesting, big bodies)
      if (at >= s.size()) break;
      const std::string chunk = s.substr(at, 1 + random.below(16));
      const std::size_t times = std::min<std::size_t>(1 + random.below(std::size_t{1} << random.below(17)),
                                                      kMaxInputBytes / chunk.size());
      std::string repeated;
      repeated.reserve(chunk.size() * times);
      for (std::size_t k = 0; k < times; ++k) repeated += chunk;
      s.insert(at, repeated);
      break;
    }
    default:   // splice: this input's head, the other's tail
      s = s.substr(0, at) + other.substr(random.below(other.size() + 1));
      break;
  }
}

}  // namespace rq::fuzz
