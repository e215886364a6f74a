// Error types shared by every stage (docs/design.md §12): the CLI maps them to exit codes.
#pragma once
#include <stdexcept>
#include <string>

namespace rq {

/// Base of every ricciquad error; the message names the stage, the element and the fix.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad user input (file, mesh, cone or domain spec): CLI exit code 3, Python ricciquad.InputError.
class InputError : public Error {
 public:
  using Error::Error;
};

/// A numerical stage could not reach its goal (no convergence, degenerate metric): exit code 4.
class NumericalError : public Error {
 public:
  using Error::Error;
};

}  // namespace rq
