#pragma once
// Runs the tsesim program that was built with the tests, for end-to-end tests of a subcommand.
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace tsesim::testing {

struct CommandResult {
  int code;            // exit status; -1 when the program did not exit normally
  std::string output;  // what `redirect` sends to the pipe
};

// `redirect` picks the captured streams: "2>&1" both, "2>/dev/null" stdout only, "2>&1 >/dev/null" stderr only.
inline CommandResult run_tsesim(const std::string& args, const std::string& redirect = "2>&1") {
  const std::string cmd = std::string(TSESIM_BINARY) + " " + args + " " + redirect;
  CommandResult r{-1, ""};
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe)) r.output += buf;
  const int status = pclose(pipe);
  if (WIFEXITED(status)) r.code = WEXITSTATUS(status);
  return r;
}

}  // namespace tsesim::testing
