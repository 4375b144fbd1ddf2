// tsesim: twin-screw extruder simulation. The subcommands register themselves (app/cmd_*.cpp).
#include <algorithm>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include <omp.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "app/command.hpp"
#include "app/option_checks.hpp"
#include "common/parallel.hpp"
#include "common/config.hpp"
#include "common/errors.hpp"
#include "common/progress.hpp"
#include "tsesim_version.hpp"

namespace tsesim::app {
std::vector<CommandInfo>& command_registry() {
  static std::vector<CommandInfo> r;
  return r;
}
}  // namespace tsesim::app

namespace {
using namespace tsesim;
using namespace tsesim::app;

// The first word of the command line where a subcommand belongs, when it names none (CLI11 then says only that a
// subcommand is required). The values of the program's own options are skipped.
std::optional<std::string> unknown_subcommand(const std::vector<std::string>& names, int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "-j" || word == "--threads" || word == "--config-dir") {
      ++i;
      continue;
    }
    if (word.empty() || word[0] == '-') continue;
    if (std::find(names.begin(), names.end(), word) != names.end()) return std::nullopt;
    return word;
  }
  return std::nullopt;
}

using Commands = std::vector<std::pair<CLI::App*, std::unique_ptr<Command>>>;

// The program's own options, before the subcommand.
struct GlobalOptions {
  bool verbose = false;
  int threads = 0;
};

void add_global_options(CLI::App& cli, Context& ctx, GlobalOptions& global) {
  cli.add_flag("-q,--quiet", ctx.quiet, "No progress output, warnings and errors only");
  cli.add_flag("-v,--verbose", global.verbose, "Debug messages");
  cli.add_option("-j,--threads", global.threads, "OpenMP threads (0: OMP_NUM_THREADS or all cores)")
      ->check(check::InRange(0, check::kMaxThreads));
  cli.add_option_function<std::string>(
         "--config-dir", [](const std::string& dir) { config::set_config_dir_option(dir); },
         "Config folder (machines/, elements/, screws/, scenes/, library/); else TSESIM_CONFIG_DIR, ./configs, the "
         "installed configs, in that order")
      ->check(CLI::ExistingDirectory);
  // Defined after --config-dir, whose value CLI11 then applies first, so that the folder shown is the one in use.
  cli.set_version_flag("--version", [] {
    return fmt::format("tsesim {} (git {})\n{}", kVersion, kGitRevision, config::describe_config_root());
  });
}

// The registered commands as subcommands, in their order in --help.
Commands add_subcommands(CLI::App& cli) {
  auto& registry = command_registry();
  std::sort(registry.begin(), registry.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
  Commands commands;
  for (const auto& info : registry) {
    CLI::App* sub = cli.add_subcommand(info.name, info.summary);
    auto cmd = info.make();
    cmd->configure(*sub);
    commands.emplace_back(sub, std::move(cmd));
  }
  return commands;
}

// The exit code where parsing ends the program (help, version, a usage error); none where a command is to run.
std::optional<int> parse_command_line(CLI::App& cli, const Commands& commands, int argc, char** argv) {
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    std::vector<std::string> names;
    for (const auto& [sub, cmd] : commands) names.push_back(sub->get_name());
    if (const auto word = unknown_subcommand(names, argc, argv)) {
      std::fprintf(stderr, "error: unknown subcommand \"%s\"; expected one of %s\n", word->c_str(),
                   fmt::format("{}", fmt::join(names, ", ")).c_str());
      return kExitInputError;
    }
    cli.exit(e);
    return kExitInputError;
  }
  return std::nullopt;
}

// The log, warnings included, goes to stderr beside the progress line: stdout carries what a command is asked for
// (`--json`, tables, CSV), which a warning would otherwise corrupt for whatever reads it.
void set_up_logging_and_threads(const Context& ctx, const GlobalOptions& global) {
  spdlog::set_default_logger(spdlog::stderr_color_mt("tsesim"));
  spdlog::set_pattern("%^%l%$: %v");
  spdlog::set_level(ctx.quiet ? spdlog::level::warn : global.verbose ? spdlog::level::debug : spdlog::level::info);
  Progress::set_quiet(ctx.quiet);
  if (global.threads > 0) omp_set_num_threads(global.threads);
}

// The command's exit code; an error it throws is reported on stderr and mapped to its exit code.
int run_command(Command& cmd, const Context& ctx) {
  try {
    return cmd.run(ctx);
  } catch (const InputError& e) {
    // Every rank reads the same input and the ranks agree on a guard stop: rank 0 reports for all.
    if (is_output_rank()) std::fprintf(stderr, "error: %s\n", e.what());
    return kExitInputError;
  } catch (const UnstableRunError& e) {
    if (is_output_rank()) std::fprintf(stderr, "error: simulation unstable: %s\n", e.what());
    return kExitUnstable;
  } catch (const std::exception& e) {
    // May be this rank's alone: each says which it is.
    if (is_output_rank()) std::fprintf(stderr, "error: %s\n", e.what());
    else std::fprintf(stderr, "error (rank %d): %s\n", mpi_rank(), e.what());
    return 1;
  }
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{
      "tsesim: co-rotating twin-screw extruder simulation (SPH calibration, element library, 1-D process model)"};
  cli.option_defaults()->always_capture_default();
  cli.require_subcommand(1);
  cli.get_formatter()->column_width(40);

  Context ctx;
  ctx.command_line.assign(argv, argv + argc);
  GlobalOptions global;
  add_global_options(cli, ctx, global);
  Commands commands = add_subcommands(cli);
  if (const auto exit_code = parse_command_line(cli, commands, argc, argv)) return *exit_code;
  set_up_logging_and_threads(ctx, global);
  for (auto& [sub, cmd] : commands)
    if (sub->parsed()) return run_command(*cmd, ctx);
  return 1;
}
