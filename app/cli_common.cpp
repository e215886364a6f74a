// Exit-code mapping, parse-error reporting and progress for the ricciquad subcommands.
#include "cli_common.h"

#include <iostream>

#include "ricciquad/core/error.h"

namespace rq::cli {
namespace {

/// Error messages may span lines (several validation errors): keep the promised single line.
std::string one_line(std::string message) {
  for (std::size_t i = message.find('\n'); i != std::string::npos; i = message.find('\n', i))
    message.replace(i, 1, i + 1 < message.size() ? "; " : "");
  return message;
}

void print_error(const std::string& command, const std::string& message) {
  std::cerr << "ricciquad " << command << ": error: " << one_line(message) << std::endl;
}

}  // namespace

std::string internal_error_text(const std::exception& e) {
  const std::string what = e.what(), prefix = "internal error: ";
  return (what.rfind(prefix, 0) == 0 ? what : prefix + what) + " (please report this input)";
}

int run_guarded(const std::string& command, const std::function<int()>& action) {
  try {
    return action();
  } catch (const InputError& e) {
    print_error(command, e.what());
    return kBadInput;
  } catch (const NumericalError& e) {
    print_error(command, e.what());
    return kNumerical;
  } catch (const std::exception& e) {
    print_error(command, internal_error_text(e));
    return kInternal;
  } catch (...) {
    print_error(command, "internal error of unknown type (please report this input)");
    return kInternal;
  }
}

int report_parse_error(const CLI::App& root, const CLI::ParseError& error) {
  const std::vector<CLI::App*> selected = root.get_subcommands();
  const CLI::App& failed = selected.empty() ? root : *selected.back();
  const std::string usage = selected.empty() ? root.help() : failed.help(root.get_name());   // "ricciquad <command>"
  if (error.get_exit_code() == 0) {   // --help or --version
    std::cout << (dynamic_cast<const CLI::CallForHelp*>(&error) ? usage : std::string(error.what()) + "\n");
    return kOk;
  }
  std::string message = error.what();
  const std::vector<std::string> unparsed = root.remaining(true);
  if (!unparsed.empty() && selected.empty()) {   // name the word that was not understood
    message = "unknown command \"" + unparsed.front() + "\"; the commands are";
    for (const CLI::App* command : root.get_subcommands([](const CLI::App*) { return true; }))
      message += " " + command->get_name();
  } else if (!unparsed.empty()) {
    message = "unknown option or extra argument \"" + unparsed.front() + "\" (" + message + ")";
  }
  const std::string name = selected.empty() ? "" : " " + failed.get_name();
  std::cerr << "ricciquad" << name << ": error: " << one_line(message) << "\n\n" << usage;
  return kUsage;
}

ProgressSink stderr_progress(const std::string& command, bool quiet) {
  if (quiet) return {};
  return [command](const std::string& line) { std::cerr << "ricciquad " << command << ": " << line << std::endl; };
}

void print_warnings(const std::string& command, const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) std::cerr << "ricciquad " << command << ": warning: " << one_line(w) << "\n";
}

void add_quiet_flag(CLI::App& app, bool& quiet) {
  app.add_flag("-q,--quiet", quiet, "Do not print progress on stderr (warnings and errors still are)");
}

void add_size_flags(CLI::App& app, double& size, int& faces) {
  CLI::Option* by_size =
      app.add_option("--size", size, "Target quad edge length in input units")->check(CLI::PositiveNumber);
  CLI::Option* by_faces = app.add_option("--faces", faces, "Approximate number of quads")->check(CLI::PositiveNumber);
  by_size->excludes(by_faces);
}

void AutoConeFlags::apply(AutoConeOptions& options) const {
  options.align_curvature = align == "curvature";
  if (max_spread > 0) options.max_log_scale_spread = max_spread;
}

void add_auto_cone_flags(CLI::App& app, AutoConeFlags& flags) {
  app.add_option("--align", flags.align,
                 "Automatic cones: align the cross field to the boundary only, or to principal curvature directions too")
      ->check(CLI::IsMember({"boundary", "curvature"}))
      ->capture_default_str();
  app.add_option("--max-spread", flags.max_spread,
                 "Automatic cones: add (3, 5) cone pairs while the log scale factor spreads more than this "
                 "(default ln 4 = 1.386)")
      ->check(CLI::PositiveNumber);
}

FeatureRequest FeatureFlags::request() const {
  FeatureRequest request;
  if (value == "none") return request;
  request.mode = FeatureRequest::Mode::Angle;
  std::size_t used = 0;
  try {
    request.angle_degrees = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != value.size() || !(request.angle_degrees > 0 && request.angle_degrees < 180))
    throw InputError("--features: expected none or a dihedral angle in degrees between 0 and 180, got \"" +
                     value + "\"");
  return request;
}

void add_feature_flags(CLI::App& app, FeatureFlags& flags) {
  app.add_option("--features", flags.value,
                 "Feature curves the quads follow: interior edges whose dihedral angle exceeds ANGLE degrees (e.g. 35), "
                 "or none. CAD curves between two CAD surfaces and the cone spec's \"features\" always are")
      ->capture_default_str();
}

RemeshRequest RemeshFlags::request() const {
  RemeshRequest request;
  request.enabled = enabled;
  if (length_option && length_option->count() > 0) request.length = length;
  return request;
}

void add_remesh_flags(CLI::App& app, RemeshFlags& flags, const std::string& default_length) {
  CLI::Option* remesh = app.add_flag(
      "--remesh", flags.enabled,
      "Remesh a mesh input isotropically first (Botsch & Kobbelt 2004), keeping its boundary, sharp edges (above "
      "35 degrees) and cone vertices; not for a domain spec (.json)");
  flags.length_option =
      app.add_option("--remesh-length", flags.length, "Target edge length of --remesh in input units (default: " +
                                                          default_length + ")")
          ->needs(remesh);
}

const char* const kConesOptionHelp =
    "Cone spec (.json); \"auto\" (the default for a mesh file, and for a domain spec without cones): "
    "automatic cones from a cross field; \"none\": no interior cones, corners \"auto\"";

}  // namespace rq::cli
