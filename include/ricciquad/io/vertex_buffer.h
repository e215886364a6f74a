// Growing list of positions shared by the mesh readers, and the "x y z" parser of text formats.
#pragma once
#include <Eigen/Core>
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "ricciquad/io/text_scanner.h"

namespace rq {

/// Largest vertex index a reader accepts (faces are stored as int).
constexpr long long kMaxVertexIndex = std::numeric_limits<int>::max();

/// Positions appended one at a time, handed over as a #V×3 matrix.
class VertexBuffer {
 public:
  /// Appends one position.
  void add(const std::array<double, 3>& p) { xyz_.insert(xyz_.end(), p.begin(), p.end()); }
  /// Makes room for n_vertices positions (a count announced by the file's header).
  void reserve(std::size_t n_vertices) { xyz_.reserve(3 * n_vertices); }
  /// Number of positions added so far.
  int size() const { return static_cast<int>(xyz_.size() / 3); }
  /// The #V×3 matrix of the positions added so far.
  Eigen::MatrixXd matrix() const;

 private:
  std::vector<double> xyz_;
};

/// Parses the next three tokens as x y z (NaN/inf kept); tokens after them are left unread.
/// Throws error_at_line when fewer than 3 tokens remain or one is not a number.
std::array<double, 3> read_coordinates(TokenScanner& tokens, const std::string& file, int line);

}  // namespace rq
