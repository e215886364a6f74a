// What the fuzz drivers do with one input: read or parse it as the CLI does, then re-derive the
// result's invariants.
#pragma once
#include <stdexcept>
#include <string>

namespace rq::fuzz {

/// Thrown when an accepted input gives a result that breaks the reader's contract (a bug).
class ContractViolation : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// Feeds `bytes` to the reader or parser of `format` (formats.h) through the CLI's entry points:
/// a mesh goes through its reader, mesh_info (what `ricciquad info` prints) and require_valid
/// (what every other command loads); a cone spec is parsed, written back and re-parsed, then
/// resolved on a fixed 4×4 grid and checked against Gauss–Bonnet; a domain spec is parsed and
/// re-checked, and with format domain-gmsh also triangulated by Gmsh when it asks for at most
/// 1000 vertices (the cones must become vertices at their positions). Returns when the
/// input is accepted, throws InputError (exit 3) or NumericalError (exit 4) when it is refused
/// and ContractViolation when the result is inconsistent; any other exception escaping is a bug.
void check_input(const std::string& format, const std::string& bytes);

}  // namespace rq::fuzz
