// Shortest-form number text for the writers (OBJ/OFF/PLY, the HTML view's JSON).
#pragma once
#include <string>

namespace rq {

/// Appends x in std::to_chars's general format with `significant_digits` digits (17 reads back
/// the identical double).
void append_real(std::string& out, double x, int significant_digits);

/// Appends the decimal digits of i.
void append_integer(std::string& out, long long i);

}  // namespace rq
