// Shared pieces of the ricciquad subcommands: exit codes, error mapping, progress on stderr.
#pragma once
#include <CLI/CLI.hpp>
#include <exception>
#include <functional>
#include <string>
#include <vector>

#include "ricciquad/cones/auto_cones.h"
#include "ricciquad/core/diagnostics.h"
#include "ricciquad/pipeline/input_features.h"
#include "ricciquad/pipeline/remesh_input.h"

namespace rq::cli {

/// Exit codes (docs/design.md §12).
enum ExitCode { kOk = 0, kInternal = 1, kUsage = 2, kBadInput = 3, kNumerical = 4 };

/// A subcommand: its CLI11 parser and the action to run once it parsed (returns the exit code).
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

/// The message of an unexpected exception (a bug): "internal error: …" once, whether or not the
/// thrower said it, and a request to report the input.
std::string internal_error_text(const std::exception& e);

/// Runs `action`, mapping InputError → 3, NumericalError → 4, any other exception → 1, each
/// with a one-line "ricciquad <command>: error: …" on stderr.
int run_guarded(const std::string& command, const std::function<int()>& action);

/// Prints a CLI11 parse error (with the usage on stderr; exit 2) or the requested help (exit 0).
int report_parse_error(const CLI::App& root, const CLI::ParseError& error);

/// Progress sink printing "ricciquad <command>: <line>" on stderr; silent when `quiet`.
ProgressSink stderr_progress(const std::string& command, bool quiet);

/// Prints each warning as "ricciquad <command>: warning: …" on stderr.
void print_warnings(const std::string& command, const std::vector<std::string>& warnings);

/// Adds the --quiet flag every long-running command has.
void add_quiet_flag(CLI::App& app, bool& quiet);

/// Adds --size H (quad edge in input units) and --faces N (approximate quad count), exclusive.
void add_size_flags(CLI::App& app, double& size, int& faces);

/// The choices of automatic cone placement on the command line.
struct AutoConeFlags {
  std::string align = "boundary";
  double max_spread = 0;   // 0: the default (ln 4)
  /// Copies the flags into `options` (target_edge untouched).
  void apply(AutoConeOptions& options) const;
};

/// Adds --align and --max-spread (automatic cones, docs/cli.md).
void add_auto_cone_flags(CLI::App& app, AutoConeFlags& flags);

/// --remesh and --remesh-length L of the commands that flatten (docs/cli.md).
/// `--features ANGLE|none` (input_features.h).
struct FeatureFlags {
  std::string value = "none";
  /// The request: "none", or the dihedral threshold in degrees (InputError when it is not a
  /// number in (0, 180)).
  FeatureRequest request() const;
};

/// Adds --features to a command that reads an input.
void add_feature_flags(CLI::App& app, FeatureFlags& flags);

struct RemeshFlags {
  bool enabled = false;
  double length = 0;
  const CLI::Option* length_option = nullptr;   // set by add_remesh_flags, to tell whether the length was given
  /// The request for FlattenOptions::remesh (its length unset when --remesh-length was not given).
  RemeshRequest request() const;
};

/// Adds --remesh and --remesh-length (which needs --remesh); the length is checked by the stage (exit 3).
void add_remesh_flags(CLI::App& app, RemeshFlags& flags, const std::string& default_length);

/// Help text of --cones for the commands that flatten.
extern const char* const kConesOptionHelp;

Command add_info_command(CLI::App& root);
Command add_domain_command(CLI::App& root);
Command add_refine_command(CLI::App& root);
Command add_flatten_command(CLI::App& root);
Command add_quad_command(CLI::App& root);
Command add_cones_command(CLI::App& root);
Command add_demo_command(CLI::App& root);
Command add_batch_command(CLI::App& root);
Command add_serve_command(CLI::App& root);

}  // namespace rq::cli
