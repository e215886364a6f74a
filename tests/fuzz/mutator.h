// Mutations of seed inputs for the fuzz drivers: byte edits for binary data, token and line
// edits for text.
#pragma once
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "random.h"

namespace rq::fuzz {

/// Largest input a mutation produces (keeps one iteration in the millisecond range).
constexpr std::size_t kMaxInputBytes = std::size_t{1} << 18;

/// Edits inputs of one format. Byte level: bit flips, random bytes, 1/2/4/8-byte overwrites with
/// boundary integers and NaN/inf bit patterns (binary counts and values), truncation, erased and
/// repeated ranges. Text level: `dictionary` words and number texts (huge, tiny, NaN, inf,
/// overflowing integers, malformed) inserted or put in place of a token (header counts and
/// fields included), lines duplicated, deleted or moved, splices with another input.
class Mutator {
 public:
  explicit Mutator(std::vector<std::string> dictionary) : dictionary_(std::move(dictionary)) {}
  /// `input` after 1 to 4 random edits, at most kMaxInputBytes long; `other` is the splice partner.
  std::string mutate(std::string input, const std::string& other, Random& random) const;

 private:
  void edit_once(std::string& input, const std::string& other, Random& random) const;
  std::vector<std::string> dictionary_;
};

}  // namespace rq::fuzz
