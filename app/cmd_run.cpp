// tsesim run: the 1-D process model of a whole screw configuration.
#include <spdlog/spdlog.h>

#include "app/command.hpp"
#include "common/config.hpp"

namespace tsesim::app {
namespace {

class RunCommand : public Command {
 public:
  void configure(CLI::App& sub) override {
    sub.add_option("screw", screw_, "Screw configuration (path, or name in configs/screws)")->required();
  }
  int run(const Context&) override {
    const auto path = config::resolve(screw_, "screws");
    config::load(path);
    spdlog::error("the 1-D process model is not there yet");
    return 1;
  }

 private:
  std::string screw_;
};

}  // namespace
TSESIM_REGISTER_COMMAND(RunCommand, "run", 10, "1-D process model of a screw configuration");
}  // namespace tsesim::app
