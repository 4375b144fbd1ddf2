// tsesim compare: the pressure and power characteristics of two element libraries side by side (Bauer 2016 §4.3,
// Fig. 4.12: triple- against double-flighted) and the table of nearest equivalents.
#include <cstdio>

#include <spdlog/spdlog.h>

#include "app/command.hpp"
#include "app/option_checks.hpp"
#include "calib/significance.hpp"
#include "common/output.hpp"
#include "onedmodel/element_library.hpp"
#include "onedmodel/equivalents.hpp"
#include "onedmodel/equivalents_report.hpp"
#include "onedmodel/flight_number_checks.hpp"
#include "onedmodel/library_errors.hpp"
#include "onedmodel/library_numerics.hpp"
#include "onedmodel/scaleup_inputs.hpp"

namespace tsesim::app {
namespace {

class CompareCommand : public Command {
 public:
  void configure(CLI::App& sub) override {
    sub.add_option("--library-from", from_,
                   "Element library of the first machine (default: configs/library/nano16.json)");
    sub.add_option("--library-to", to_,
                   "Element library of the second machine (default: configs/library/micro27.json)");
    sub.add_option("-o,--output", output_, "Run folder (default: out/compare-<library>-<library>, the file names)")
        ->check(check::OutputFolder);
    sub.footer(
        std::string("Nearest equivalents: ") + oned::kDistanceDefinition +
        ". Warns (terminal, run.json, equivalents.md) where the two libraries differ in numerics, in resolution "
        "dx/D or in calibration Reynolds number, and states each library's error bound. bauer2016_checks.md checks "
        "the statements of Bauer 2016 §4.3 on triple- against double-flighted elements with the coefficients' "
        "errors.");
  }

  int run(const Context& ctx) override {
    using namespace tsesim::oned;
    const auto from_path = library_or_shipped(from_, "nano16", "--library-from");
    const auto to_path = library_or_shipped(to_, "micro27", "--library-to");
    const ElementLibrary from = load_library(from_path), to = load_library(to_path);
    const auto table = nearest_equivalents(from, to);
    const auto warnings = numerics_warnings(from, to);
    for (const auto& w : warnings) spdlog::warn("{}", w);
    const auto bounds = error_bounds(from, to);
    log_error_bounds(bounds);
    const auto stem = from_path.stem().string() + "-" + to_path.stem().string();
    RunFolder folder(output_.empty() ? default_output_dir("compare", stem) : std::filesystem::path(output_), "compare",
                     ctx.command_line);
    write_comparison(folder, from, to, table, {warnings, statements(bounds)});
    const FlightChecks checks = flight_number_checks(from, to, calib::significance_threshold);
    folder.write_text("bauer2016_checks.md", flight_checks_markdown(checks, from, to));
    folder.write_text("bauer2016_checks.csv", flight_checks_table(checks).csv());
    folder.finish({{"library_from", from_path.string()}, {"library_to", to_path.string()}},
                  {{"warnings", warnings},
                   {"error_bounds", statements(bounds)},
                   {"distance", kDistanceDefinition},
                   {"equivalents", equivalents_json(table)},
                   {"bauer2016_checks", flight_checks_json(checks)}});
    if (!ctx.quiet) {
      std::printf("%s\n\n", kDistanceDefinition);
      std::fputs(equivalents_table(table, from, to).terminal().c_str(), stdout);
      std::puts("\nBauer 2016 §4.3 (bauer2016_checks.md: values, errors, t):");
      if (!checks.not_applicable.empty()) std::printf("  %s\n", checks.not_applicable.c_str());
      for (const auto& [claim, verdict] : checks.claims) std::printf("  %-80s %s\n", claim.c_str(), verdict.c_str());
    }
    spdlog::info("wrote {}", folder.dir().string());
    return 0;
  }

 private:
  std::string from_, to_, output_;
};

}  // namespace
TSESIM_REGISTER_COMMAND(CompareCommand, "compare", 11,
                        "Characteristics of two element libraries side by side, nearest equivalents");
}  // namespace tsesim::app
