// Position accumulation and coordinate parsing for the mesh readers.
#include "ricciquad/io/vertex_buffer.h"

namespace rq {

Eigen::MatrixXd VertexBuffer::matrix() const {
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
  return Eigen::Map<const RowMajor>(xyz_.data(), size(), 3);
}

std::array<double, 3> read_coordinates(TokenScanner& tokens, const std::string& file, int line) {
  std::array<double, 3> p{};
  std::string_view token;
  for (int i = 0; i < 3; ++i) {
    if (!tokens.next(token))
      throw error_at_line(file, line, "expected 3 coordinates, found " + std::to_string(i));
    if (!parse_double(token, p[i]))
      throw error_at_line(file, line, "non-numeric coordinate " + quoted_token(token));
  }
  return p;
}

}  // namespace rq
