// tsesim reference: the command-line reference of docs/reference/cli.md, printed from the declarations of every
// command, or with --numerics the numerical parameters' reference of docs/reference/numerics.md. Hidden from --help: it
// documents the program rather than running part of it.
#include <cstdio>

#include "app/cli_reference.hpp"
#include "app/command.hpp"
#include "sph/numerics/parameter.hpp"

namespace tsesim::app {
namespace {

class ReferenceCommand : public Command {
 public:
  void configure(CLI::App& sub) override {
    root_ = sub.get_parent();
    sub.group("");
    sub.add_flag("--markdown", markdown_, "Print the reference as Markdown (the only format)")->required();
    sub.add_flag("--numerics", numerics_, "The numerical parameters' reference (docs/reference/numerics.md) in place "
                                          "of the command line's");
  }

  int run(const Context&) override {
    std::fputs((numerics_ ? sph::numerical_parameters_markdown() : cli_reference_markdown(*root_)).c_str(), stdout);
    return 0;
  }

 private:
  const CLI::App* root_ = nullptr;
  bool markdown_ = false, numerics_ = false;
};

}  // namespace
TSESIM_REGISTER_COMMAND(ReferenceCommand, "reference", 1000, "The command-line reference as Markdown");
}  // namespace tsesim::app
