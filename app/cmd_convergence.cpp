// tsesim convergence: one element's characteristic from libraries calibrated at several particle spacings,
// extrapolated to zero spacing, so that each coefficient carries a numerical error beside its statistical one; or
// from libraries calibrated at several viscosities, against the Reynolds number, extrapolated to creeping flow.
#include <cstdio>

#include <fmt/format.h>

#include "app/command.hpp"
#include "app/option_checks.hpp"
#include "calib/spacing_convergence.hpp"
#include "common/errors.hpp"
#include "common/output.hpp"

namespace tsesim::app {
namespace {

class ConvergenceCommand : public Command {
 public:
  void configure(CLI::App& sub) override {
    sub.add_option("--element", element_, "Element name, as in the libraries (e.g. C15)")->required();
    sub.add_option("--series", series_,
                   "LABEL=LIB,LIB,... : libraries of one way of computing the element at different spacings "
                   "(repeatable, e.g. gap=a.json,b.json,c.json)")
        ->required();
    sub.add_option("--against", against_,
                   "What the libraries of a series differ in: spacing (their particle spacing, extrapolated to "
                   "dx -> 0) or reynolds (their Re_E = n D^2 rho / eta, extrapolated to Re -> 0)")
        ->check(CLI::IsMember({"spacing", "reynolds"}));
    sub.add_option("--assumed-order", order_, "Order p of q0 + b dx^p used where a series has only two spacings")
        ->check(check::InRange(0.5, 4.0));
    sub.add_option("-o,--output", out_, "Run folder (default out/convergence-<element>)")->check(check::OutputFolder);
  }

  int run(const Context& ctx) override {
    std::vector<calib::SpacingSeries> series;
    for (const auto& s : series_) {
      const auto eq = s.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == s.size())
        throw InputError(fmt::format("--series: expected LABEL=LIB,LIB,...; got \"{}\"", s));
      calib::SpacingSeries one{s.substr(0, eq), {}};
      std::string rest = s.substr(eq + 1);
      for (std::size_t at = 0; at <= rest.size();) {
        const auto comma = rest.find(',', at);
        const auto file = rest.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
        if (!file.empty()) one.libraries.emplace_back(file);
        if (comma == std::string::npos) break;
        at = comma + 1;
      }
      series.push_back(std::move(one));
    }
    const auto result = calib::spacing_convergence(
        element_, series, order_,
        against_ == "reynolds" ? calib::StudyVariable::reynolds : calib::StudyVariable::spacing);
    RunFolder folder(out_.empty() ? default_output_dir("convergence", element_) : std::filesystem::path(out_),
                     "convergence", ctx.command_line);
    calib::write_convergence_files(folder, result);
    folder.write_json("convergence.json", calib::convergence_json(result));
    folder.finish({{"element", element_}, {"against", against_}, {"assumed_order", order_}});
    std::fputs(calib::convergence_table(result).c_str(), stdout);
    if (!ctx.quiet) std::fputs(fmt::format("\nwritten to {}\n", folder.dir().string()).c_str(), stdout);
    return 0;
  }

 private:
  std::string element_, out_, against_ = "spacing";
  std::vector<std::string> series_;
  double order_ = 1.0;
};

}  // namespace
TSESIM_REGISTER_COMMAND(ConvergenceCommand, "convergence", 57,
                        "A characteristic's coefficients against the particle spacing (or the Reynolds number), "
                        "extrapolated to zero");
}  // namespace tsesim::app
