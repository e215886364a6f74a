// The input formats the fuzz drivers mutate, with their file extension and mutation dictionary.
#pragma once
#include <string>
#include <vector>

namespace rq::fuzz {

/// One fuzzed format: corpus/<name>/ holds its seeds, files of it end in `extension`.
struct FuzzFormat {
  std::string name;
  std::string extension;
  std::vector<std::string> dictionary;   // keywords and fragments the mutator inserts
};

/// obj, off, ply-ascii, ply-binary, stl-ascii, stl-binary (the mesh readers), cones and domain
/// (the JSON spec parsers), and domain-gmsh (domain specs triangulated too; its seeds are
/// domain's).
const std::vector<FuzzFormat>& fuzz_formats();

/// The format called `name`; throws std::invalid_argument listing the names when there is none.
const FuzzFormat& fuzz_format(const std::string& name);

}  // namespace rq::fuzz
