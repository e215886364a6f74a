// JSON helpers shared by the cone-spec and domain-spec parsers.
#include "spec_json.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "ricciquad/core/error.h"

namespace rq::spec_json {
namespace {

/// Largest valence accepted: far beyond any meaningful quad-mesh singularity, and small enough
/// that Gauss–Bonnet sums never overflow.
constexpr int kMaxValence = 1000;

std::string line_and_column(const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

/// An integer-valued JSON number (5 or 5.0), or InputError naming `context`.
long long integer(const nlohmann::json& value, const std::string& context) {
  const double x = number(value, context);
  if (x != std::floor(x) || std::fabs(x) > 1e15)
    throw InputError(context + " must be an integer, got " + format(x));
  return static_cast<long long>(x);
}

ConeEntry entry(const nlohmann::json& value, const std::string& context) {
  require_known_keys(value, context, {"vertex", "position", "valence"});
  const bool has_vertex = value.contains("vertex"), has_position = value.contains("position");
  if (has_vertex == has_position)
    throw InputError(context + (has_vertex ? " has both \"vertex\" and \"position\": keep exactly one"
                                           : " has neither \"vertex\" nor \"position\": give one of them"));
  ConeEntry e;
  if (has_vertex) {
    const long long v = integer(value["vertex"], context + ".vertex");
    if (v < 0 || v > std::numeric_limits<int>::max())
      throw InputError(context + ".vertex must be a vertex index (0-based, ≥ 0), got " + std::to_string(v));
    e.vertex = static_cast<int>(v);
  } else {
    e.position = point(value["position"], context + ".position");
  }
  if (!value.contains("valence"))
    throw InputError(context + " has no \"valence\": add \"valence\": k with k ≥ 1 (4 is regular inside, "
                               "2 on the boundary)");
  const long long k = integer(value["valence"], context + ".valence");
  if (k < 1 || k > kMaxValence)
    throw InputError(context + ".valence must be an integer from 1 to " + std::to_string(kMaxValence) + ", got " +
                     std::to_string(k));
  e.valence = static_cast<int>(k);
  return e;
}

std::vector<ConeEntry> entry_list(const nlohmann::json& value, const std::string& context) {
  if (!value.is_array())
    throw InputError(context + " must be a list of {\"vertex\" or \"position\", \"valence\"} entries");
  std::vector<ConeEntry> list;
  for (std::size_t i = 0; i < value.size(); ++i) list.push_back(entry(value[i], context + "[" + std::to_string(i) + "]"));
  return list;
}

}  // namespace

nlohmann::json parse_text(const std::string& text, const std::string& where) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    std::string reason = e.what();
    const std::size_t colon = reason.find(": ", reason.find("parse error"));
    if (colon != std::string::npos) reason = reason.substr(colon + 2);
    throw InputError(where + ": JSON syntax error at " + line_and_column(text, e.byte) + ": " + reason);
  } catch (const nlohmann::json::out_of_range& e) {   // a number literal beyond the double range
    std::string reason = e.what();
    reason = reason.substr(reason.find(']') + 1);
    throw InputError(where + ": JSON number out of range:" + reason + " (numbers must lie within ±1.7e308)");
  }
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file: check the path and its permissions");
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path + ": reading the file failed");
  return ss.str();
}

void require_known_keys(const nlohmann::json& value, const std::string& context,
                        std::initializer_list<const char*> allowed) {
  std::string names;
  for (const char* a : allowed) names += std::string(names.empty() ? "" : ", ") + "\"" + a + "\"";
  if (!value.is_object()) throw InputError(context + " must be a JSON object with keys " + names);
  for (auto it = value.begin(); it != value.end(); ++it) {
    bool known = false;
    for (const char* a : allowed) known = known || it.key() == a;
    if (!known) throw InputError(context + ": unknown key \"" + it.key() + "\" (allowed: " + names + ")");
  }
}

double number(const nlohmann::json& value, const std::string& context) {
  if (!value.is_number()) throw InputError(context + " must be a number, got " + value.dump());
  const double x = value.get<double>();
  if (!std::isfinite(x)) throw InputError(context + " must be a finite number");
  return x;
}

Eigen::Vector3d point(const nlohmann::json& value, const std::string& context) {
  if (!value.is_array() || value.size() < 2 || value.size() > 3)
    throw InputError(context + " must be a point [x, y] or [x, y, z], got " + value.dump());
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < value.size(); ++i)
    p[static_cast<int>(i)] = number(value[i], context + "[" + std::to_string(i) + "]");
  return p;
}

ConeSpec cone_members(const nlohmann::json& object, const std::string& where) {
  ConeSpec spec;
  if (object.contains("cones")) spec.cones = entry_list(object["cones"], where + ": cones");
  if (object.contains("corners")) {
    const nlohmann::json& c = object["corners"];
    if (c.is_string() && c.get<std::string>() == "auto") {
      spec.corners = ConeSpec::Corners::Auto;
    } else if (c.is_string() && c.get<std::string>() == "none") {
      spec.corners = ConeSpec::Corners::None;
    } else if (c.is_array()) {
      spec.corners = ConeSpec::Corners::List;
      spec.corner_list = entry_list(c, where + ": corners");
    } else {
      throw InputError(where + ": corners must be \"auto\", \"none\" or a list of {\"vertex\" or \"position\", "
                               "\"valence\"} entries, got " + c.dump());
    }
  }
  return spec;
}

std::string format(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

std::string format(const Eigen::Vector3d& p) {
  return "(" + format(p.x()) + ", " + format(p.y()) + ", " + format(p.z()) + ")";
}

}  // namespace rq::spec_json

namespace rq {

std::string cone_spec_json(const ConeSpec& spec) {
  auto entries = [](const std::vector<ConeEntry>& list) {
    nlohmann::json out = nlohmann::json::array();
    for (const ConeEntry& e : list) {
      nlohmann::json j = {{"valence", e.valence}};
      if (e.vertex) j["vertex"] = *e.vertex;
      else if (e.position) j["position"] = {e.position->x(), e.position->y(), e.position->z()};
      out.push_back(j);
    }
    return out;
  };
  nlohmann::json root = {{"cones", entries(spec.cones)}};
  if (spec.corners == ConeSpec::Corners::List) root["corners"] = entries(spec.corner_list);
  else root["corners"] = spec.corners == ConeSpec::Corners::Auto ? "auto" : "none";
  if (!spec.features.empty()) {
    nlohmann::json lines = nlohmann::json::array();
    for (const auto& [a, b] : spec.features) lines.push_back({a, b});
    root["features"] = lines;
  }
  return root.dump(2);
}

}  // namespace rq
