// JSON helpers shared by the cone-spec and domain-spec parsers (private to the library).
#pragma once
#include <Eigen/Core>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>

#include "ricciquad/cones/cone_spec.h"

namespace rq::spec_json {

/// Parses JSON text; a syntax error becomes an InputError naming `where`, the line and the column.
nlohmann::json parse_text(const std::string& text, const std::string& where);

/// Reads a whole file for a spec parser; throws InputError naming the file when it is unreadable.
std::string read_file(const std::string& path);

/// Throws InputError unless `value` is an object whose keys are all in `allowed` (listed in the message).
void require_known_keys(const nlohmann::json& value, const std::string& context,
                        std::initializer_list<const char*> allowed);

/// A finite number, or InputError naming `context`.
double number(const nlohmann::json& value, const std::string& context);

/// A 2D or 3D point ([x, y] means z = 0), or InputError naming `context`.
Eigen::Vector3d point(const nlohmann::json& value, const std::string& context);

/// Reads the "cones" and "corners" members of a cone or domain spec object (docs/design.md §4).
ConeSpec cone_members(const nlohmann::json& object, const std::string& where);

/// A short human-readable form of a number (up to 6 significant digits) or of a point.
std::string format(double x);
std::string format(const Eigen::Vector3d& p);

}  // namespace rq::spec_json
