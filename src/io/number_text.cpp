// Number text by std::to_chars: locale-free and exact.
#include "ricciquad/io/number_text.h"

#include <charconv>

namespace rq {

void append_real(std::string& out, double x, int significant_digits) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::general, significant_digits);
  out.append(buffer, result.ptr);
}

void append_integer(std::string& out, long long i) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, i);
  out.append(buffer, result.ptr);
}

void append_row(std::string& out, std::string_view keyword, const Eigen::MatrixXd& M, Eigen::Index row) {
  out += keyword;
  for (Eigen::Index c = 0; c < M.cols(); ++c) {
    if (c > 0 || !keyword.empty()) out += ' ';
    append_real(out, M(row, c), 17);
  }
  out += '\n';
}

}  // namespace rq
