#pragma once
// Runs the tsesim program that was built with the tests, for end-to-end tests of a subcommand.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace tsesim::testing {

struct CommandResult {
  int code;            // exit status; -1 when the program did not exit normally
  std::string output;  // what `redirect` sends to the pipe
};

// Runs a shell command line and captures what it writes to the pipe.
inline CommandResult run_command(const std::string& cmd) {
  CommandResult r{-1, ""};
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe)) r.output += buf;
  const int status = pclose(pipe);
  if (WIFEXITED(status)) r.code = WEXITSTATUS(status);
  return r;
}

// `redirect` picks the captured streams: "2>&1" both, "2>/dev/null" stdout only, "2>&1 >/dev/null" stderr only.
// `env` is put before the program, as `NAME=VALUE ...` for the shell.
inline CommandResult run_tsesim_with(const std::string& env, const std::string& args,
                                     const std::string& redirect = "2>&1") {
  return run_command(env + " " + std::string(TSESIM_BINARY) + " " + args + " " + redirect);
}

inline CommandResult run_tsesim(const std::string& args, const std::string& redirect = "2>&1") {
  return run_tsesim_with("", args, redirect);
}

// A copy of the shipped configs/ in `dir` without its element libraries, for TSESIM_CONFIG_DIR: the machines,
// elements and screws are there, no library is shipped. Returns the environment assignment that selects it.
inline std::string config_dir_without_libraries(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path shipped = fs::path(TSESIM_SOURCE_DIR) / "configs";
  for (const auto& e : fs::directory_iterator(shipped))
    if (e.path().filename() != "library") fs::copy(e.path(), dir / e.path().filename(), fs::copy_options::recursive);
  return "TSESIM_CONFIG_DIR=" + dir.string();
}

}  // namespace tsesim::testing
