// tsesim library: an element library read back through the 1-D model's loader, as a table of its elements and
// the trend checks of Bauer 2016 §4.1 and the check of Stokes reciprocity (calib/library_trends), so that a README can
// quote what a library shows; `tsesim library merge` joins libraries of one machine (calib/library_merge).
#include <cstdio>
#include <fstream>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/command.hpp"
#include "calib/library_merge.hpp"
#include "calib/library_trends.hpp"
#include "calib/library_writer.hpp"
#include "calib/numerical_error.hpp"
#include "common/config.hpp"
#include "common/errors.hpp"
#include "common/output.hpp"
#include "onedmodel/element_library.hpp"
#include "tsesim_version.hpp"

namespace tsesim::app {
namespace {

class LibraryCommand : public Command {
 public:
  void configure(CLI::App& sub) override {
    sub.add_option("library", file_, "Element library JSON (a path, or a name in configs/library)");
    sub.add_flag("--json", json_, "The trend checks as JSON instead of the table");
    merge_ = sub.add_subcommand("merge", "Merge the element entries of libraries of one machine into a new library");
    merge_->add_option("inputs", merge_inputs_, "Libraries to merge (paths, or names in configs/library)")
        ->required()
        ->expected(2, -1);
    merge_->add_option("-o,--output", merge_output_, "The merged library file")->required();
    merge_->add_option("--prefer", prefer_, "Where an element is in several inputs, take the entry of this input");
    merge_->add_flag("--allow-mixed", allow_mixed_,
                     "Merge entries of different numerics or resolution (a warning each, recorded in the library's "
                     "provenance) instead of refusing");
    merge_->add_flag("--replace-library", replace_library_,
                     "Replace the output file when it exists, keeping the previous version as <file>.bak");
  }

  int run(const Context& ctx) override {
    if (merge_->parsed()) return merge(ctx);
    if (file_.empty()) throw InputError("library: give a library file (or name), or `library merge A B -o C`");
    const auto path = config::resolve(file_, "library");
    oned::load_library(path);  // validates; the checks read the document itself for errors and fit points
    std::ifstream in(path);
    const auto lib = nlohmann::json::parse(in);
    const auto checks = calib::trend_checks(lib);
    if (json_) {
      nlohmann::json out = nlohmann::json::array();
      for (const auto& c : checks)
        out.push_back({{"claim", c.claim}, {"verdict", c.verdict}, {"evidence", c.evidence}});
      std::puts(out.dump(2).c_str());
      return 0;
    }
    std::fputs(fmt::format("{} ({}), {} elements\n\n", path.string(), lib.at("machine").at("name").get<std::string>(),
                           lib.at("elements").size()).c_str(), stdout);
    std::fputs(calib::library_table(lib).c_str(), stdout);
    std::fputs(("\n" + calib::numerical_error_notes(lib)).c_str(), stdout);
    std::fputs(
        "\nchecks (the trends of Bauer 2016 §4.1 and Stokes reciprocity; a step counts when it exceeds t combined "
        "standard errors, t Student's 95 % quantile):\n",
        stdout);
    for (const auto& c : checks)
      std::fputs(fmt::format("  {:<48} {:<16} {}\n", c.claim, c.verdict, c.evidence).c_str(), stdout);
    return 0;
  }

 private:
  int merge(const Context& ctx) {
    const std::filesystem::path output(merge_output_);
    calib::require_library_target(output, replace_library_, "-o");
    std::vector<calib::LibraryInput> inputs;
    calib::MergeRules rules;
    rules.allow_mixed = allow_mixed_;
    for (const auto& name : merge_inputs_) {
      const auto path = config::resolve(name, "library");
      oned::load_library(path);  // each input is a library the model accepts
      std::ifstream in(path);
      inputs.push_back({path.string(), nlohmann::json::parse(in)});
      std::error_code ec;
      if (!prefer_.empty() && (name == prefer_ || std::filesystem::equivalent(prefer_, path, ec)))
        rules.prefer = inputs.size() - 1;
    }
    if (!prefer_.empty() && !rules.prefer)
      throw InputError(fmt::format("--prefer {}: not one of the inputs", prefer_));
    auto merged = calib::merge_libraries(inputs, rules);
    for (const auto& m : merged.mixed) spdlog::warn("mixed numerics: {}", m);
    auto& provenance = merged.library["provenance"];
    provenance["command_line"] = ctx.command_line;
    provenance["tsesim_version"] = kVersion;
    provenance["git_revision"] = kGitRevision;
    provenance["date_utc"] = utc_now_iso();
    if (replace_library_) calib::back_up_library(output);
    calib::write_library(output, merged.library);
    spdlog::info("wrote {}: {} elements from {} libraries", output.string(), merged.library["elements"].size(),
                 inputs.size());
    return 0;
  }

  std::string file_, merge_output_, prefer_;
  std::vector<std::string> merge_inputs_;
  bool json_ = false, allow_mixed_ = false, replace_library_ = false;
  CLI::App* merge_ = nullptr;
};

}  // namespace
TSESIM_REGISTER_COMMAND(LibraryCommand, "library", 55,
                        "Table and the trend checks of Bauer 2016 of an element library; merge libraries");
}  // namespace tsesim::app
