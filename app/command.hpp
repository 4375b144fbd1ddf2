#pragma once
// A subcommand of tsesim. Each lives in its own app/cmd_*.cpp and registers itself with
// TSESIM_REGISTER_COMMAND, so adding one never touches main.cpp.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace tsesim::app {

struct Context {
  std::vector<std::string> command_line;  // argv as given, for run.json
  bool quiet = false;
};

class Command {
 public:
  virtual ~Command() = default;
  // Declares options on the subcommand; values land in members of the derived class.
  virtual void configure(CLI::App& sub) = 0;
  // Runs after a successful parse; returns the exit code. Errors are thrown (see common/errors.hpp).
  virtual int run(const Context& ctx) = 0;
};

struct CommandInfo {
  std::string name;
  std::string summary;
  int order;  // position in --help
  std::function<std::unique_ptr<Command>()> make;
};

std::vector<CommandInfo>& command_registry();

struct CommandRegistrar {
  explicit CommandRegistrar(CommandInfo info) { command_registry().push_back(std::move(info)); }
};

}  // namespace tsesim::app

#define TSESIM_REGISTER_COMMAND(Class, name, order, summary)                                        \
  static const ::tsesim::app::CommandRegistrar tsesim_registrar_##Class{::tsesim::app::CommandInfo{ \
      name, summary, order, [] { return std::unique_ptr<::tsesim::app::Command>(new Class()); }}}
