// Shortest-form number text for the writers (OBJ/OFF/PLY, the HTML view's JSON).
#pragma once
#include <Eigen/Core>
#include <string>
#include <string_view>

namespace rq {

/// Appends x in std::to_chars's general format with `significant_digits` digits (17 reads back
/// the identical double).
void append_real(std::string& out, double x, int significant_digits);

/// Appends the decimal digits of i.
void append_integer(std::string& out, long long i);

/// Appends `keyword` (if any) and row `row` of M at 17 significant digits, separated by spaces,
/// and a newline ("v x y z\n", or "x y z\n" for an empty keyword).
void append_row(std::string& out, std::string_view keyword, const Eigen::MatrixXd& M, Eigen::Index row);

}  // namespace rq
