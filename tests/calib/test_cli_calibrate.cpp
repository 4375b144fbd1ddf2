// tsesim calibrate and tsesim library end to end: a campaign whose run the guard must stop, and bad requests; the
// campaign logic itself is tested with exact characteristics in test_campaign.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>

#include <fmt/format.h>

#include "calib/library_writer.hpp"
#include "support/run_tsesim.hpp"
#include "support/temp_dir.hpp"

using tsesim::testing::TempDir;
using tsesim::testing::run_tsesim;
namespace fs = std::filesystem;

TEST(CalibCli, AnElementWhoseRunFailsLeavesNoLibraryAndNoCacheEntry) {
  // At c = 0.5 m/s, rho c^2 = 250 Pa: the screws' drag pressure of some 100 Pa alone is a density change near
  // the guard's 0.1, and the flow speed near the Mach limit 0.5 c. The campaign reports the stop with the element,
  // f_z and the run's own diagnosis, and exits with code 3.
  TempDir tmp;
  const auto r = run_tsesim("-q -j 1 calibrate --machine nano16 --elements C15 --quick --max-density-deviation 0.1 "
                            "--sound-speed-m-s 0.5 -o " + tmp.path().string());
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("error: C15 f_z = 0 m/s2: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("library not written: C15 not calibrated"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(tmp.path() / "library.json"));
  EXPECT_TRUE(!fs::exists(tmp.path() / "runs") || fs::is_empty(tmp.path() / "runs"));
}

TEST(CalibCli, BadRequestsAreInputErrors) {
  TempDir tmp;
  const std::string shipped = std::string(TSESIM_SOURCE_DIR) + "/configs/library/nano16.json";
  const std::string library = (tmp.path() / "library.json").string();
  // Each request, and the part of the message that names what is wrong.
  const std::pair<std::string, std::string> refused[] = {
      {"--elements C99", "\"C99\" is not in the catalog"},
      {"--quick --output " + shipped, "--quick never writes the shipped library"},
      {"--elements C15 --element-dx-mm C15=abc", "--element-dx-mm \"C15=abc\": expected ID=MM with MM a finite number > 0"},
      {"--elements C15 --element-repulsion-r0-over-dx K6O=0.1", "--element-repulsion-r0-over-dx K6O: nano16 has no such element"},
      {"--elements C15 --element-pbg-Pa C15=-3", "--element-pbg-Pa \"C15=-3\": expected ID=PA with PA a finite number > 0"},
      {"--elements C15 --element-points C15=2.5", "--element-points C15=2.5: expected a whole number of points from 2 to 20"},
      {"--elements C15 --element-extra-points C15=1.5", "--element-extra-points C15=1.5: expected a whole number from 0 to 10"},
      {"--elements C15 --extra-points -1", "--extra-points"},
      {"--elements C15 --mixing-rev 0", "--mixing-rev"},
      {"--elements C15 --element-mixing-rev C15=0", "--element-mixing-rev \"C15=0\": expected ID=R with R a finite number > 0"},
      {"--elements C15 --tol-abs-vstar -1e-3", "--tol-abs-vstar"},
      {"--elements C15 --tracer-start-rev -1", "--tracer-start-rev"},
      {"--elements C15 --viscosity-Pa-s 0", "--viscosity-Pa-s"},
      {"--elements C15 --box-mm -0.5", "--box-mm"},
      {"--elements C15 --overshoot 0.9", "--overshoot"},  // the farthest point must lie beyond back-flow
      {"--elements C15 --dt-factor 1.5", "--dt-factor"},   // beyond the stability limit
      {"--elements C15 --cell-length-mm -5", "--cell-length-mm"},
      {"--elements C15 --window-tau 0", "--window-tau"},
      {"--elements C15 --spin-up-rev -1", "--spin-up-rev"},
      {"--elements C15 --element-spin-up-rev C15=-1",
       "--element-spin-up-rev \"C15=-1\": expected ID=REV with REV a finite number >= 0"},
      {"--elements C15 --element-max-rev C15=0", "--element-max-rev \"C15=0\": expected ID=REV with REV a finite number > 0"},
      {"--elements C15 --spin-up-rev 2 --max-rev 2", "C15: a spin-up of 2 rev (--spin-up-rev, --element-spin-up-rev) is not below "
                                         "its revolution limit of 2"},
  };
  for (const auto& [args, message] : refused) {
    // A library path of its own, so that no request meets the shipped library's refusal first.
    const std::string output = args.find("--output") == std::string::npos ? " --output " + library : "";
    const auto r = run_tsesim("calibrate --machine nano16 " + args + output + " -o " + tmp.path().string());
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
  }
  // The plan and mixing options parse: the error is then the unknown element's.
  const auto parsed = run_tsesim("calibrate --machine nano16 --elements C99 --extra-points 0 --element-extra-points "
                                 "C99=0 --mixing-rev 1.5 --tol-abs-vstar 1e-3 --tracer-start-rev 0.1 --box-mm 0.8 --cached-only "
                                 "--viscosity-Pa-s 0.3 --dt-factor 0.5 --cell-length-mm 15 --window-tau 3 --min-tau 5 "
                                 "--output " + library + " -o " +
                                 tmp.path().string());
  EXPECT_NE(parsed.output.find("\"C99\" is not in the catalog"), std::string::npos) << parsed.output;
}

TEST(CalibCli, AnExistingLibraryIsReplacedOnlyWithReplaceLibraryWhichKeepsTheOldOneBesideIt) {
  // C15 of the shipped NANO16 library, refitted from a copy of its cached runs (nothing is simulated).
  TempDir tmp;
  fs::create_directories(tmp.path() / "runs");
  for (const auto& e : fs::directory_iterator(std::string(TSESIM_SOURCE_DIR) + "/configs/library/runs/nano16"))
    if (e.path().filename().string().rfind("C15_", 0) == 0) fs::copy_file(e.path(), tmp.path() / "runs" / e.path().filename());
  const fs::path library = tmp.path() / "library.json";
  std::ofstream(library) << "{\"previous\": true}\n";
  const std::string command =
      "-q calibrate --machine nano16 --elements C15 --dx-mm 0.4 --points 3 --box-mm 0.8333 --tracer-start-rev 0.1 "
      "--mixing-rev 2 --element-mixing-rev C15=5 --warm-start --cached-only --cache " + (tmp.path() / "runs").string() +
      " --output " + library.string() + " -o " + (tmp.path() / "plots").string();
  const auto refused = run_tsesim(command);
  EXPECT_EQ(refused.code, 2) << refused.output;
  EXPECT_NE(refused.output.find("give --replace-library"), std::string::npos) << refused.output;
  EXPECT_FALSE(fs::exists(tmp.path() / "plots"));
  const auto replaced = run_tsesim(command + " --replace-library");
  ASSERT_EQ(replaced.code, 0) << replaced.output;
  std::ifstream backup(tmp.path() / "library.json.bak");
  std::string previous;
  std::getline(backup, previous);
  EXPECT_EQ(previous, "{\"previous\": true}");
  std::ifstream is(library);
  EXPECT_EQ(nlohmann::json::parse(is).at("elements").at(0).at("name"), "C15");
}

namespace {
// Every file under `dir` and its bytes.
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    std::ifstream in(e.path(), std::ios::binary);
    files[fs::relative(e.path(), dir).string()] = std::string(std::istreambuf_iterator<char>(in), {});
  }
  return files;
}
}  // namespace

TEST(CalibCli, ALibraryRegeneratedWithTheDefaultOutputsGoesToItsRunFolderAndLeavesConfigsUntouched) {
  // The shipped NANO16 library's own command, narrowed to C15 and refitted from the shipped run cache (nothing is
  // simulated), in a working folder of its own: the library goes to out/calibrate-nano16/library.json there.
  TempDir tmp;
  const fs::path configs = fs::path(TSESIM_SOURCE_DIR) / "configs";
  const auto before = tree(configs);
  std::ifstream is(configs / "library" / "nano16.json");
  const auto shipped = nlohmann::json::parse(is);
  std::string args;
  const auto& line = shipped.at("provenance").at("command_line");
  for (std::size_t i = 1; i < line.size(); ++i) args += " " + line[i].get<std::string>();
  const auto r = tsesim::testing::run_command("cd " + tmp.path().string() + " && " + TSESIM_BINARY + " -q" + args +
                                              " --elements C15 --cached-only 2>&1");
  ASSERT_EQ(r.code, 0) << args << "\n" << r.output;
  const fs::path library = tmp.path() / "out" / "calibrate-nano16" / "library.json";
  ASSERT_TRUE(fs::exists(library)) << r.output;
  std::ifstream lis(library);
  const auto lib = nlohmann::json::parse(lis);
  ASSERT_EQ(lib.at("elements").size(), 1u);
  // The same fit as the shipped one: the points are summed in the order the campaign meets them, so the last bit of
  // a coefficient may differ, nothing more.
  const auto& fitted = lib.at("elements").at(0).at("characteristic");
  const auto& expected = shipped.at("elements").at(1).at("characteristic");
  ASSERT_EQ(fitted.size(), expected.size()) << fitted.dump();
  for (const auto& [key, value] : expected.items()) {
    ASSERT_TRUE(fitted.contains(key)) << key;
    if (value.is_number_float())
      EXPECT_NEAR(fitted.at(key).get<double>(), value.get<double>(), 1e-12 * std::abs(value.get<double>())) << key;
    else
      EXPECT_EQ(fitted.at(key), value) << key;
  }
  std::ifstream ris(tmp.path() / "out" / "calibrate-nano16" / "run.json");
  const auto files = nlohmann::json::parse(ris).at("files");
  EXPECT_NE(std::find(files.begin(), files.end(), "library.json"), files.end()) << files.dump();
  EXPECT_TRUE(tree(configs) == before) << "calibrate changed a file under configs/";

  // Run again into the same folder, its library is not written over.
  const auto again = tsesim::testing::run_command("cd " + tmp.path().string() + " && " + TSESIM_BINARY + " -q" +
                                                  args + " --elements C15 --cached-only 2>&1");
  EXPECT_EQ(again.code, 2) << again.output;
  EXPECT_NE(again.output.find("-o: the library out/calibrate-nano16/library.json exists; give --replace-library"),
            std::string::npos)
      << again.output;
}

TEST(CalibCli, QuickIsTheLibrarysNumericsAtACoarseSpacingAndAGivenOptionWins) {
  // Nothing is cached under the quick campaign's own folder, so --cached-only fails at the first point; run.json
  // still records the settings the campaign ran with.
  TempDir tmp;
  const auto r = run_tsesim("-q calibrate --machine nano16 --elements C15 --quick --cached-only --shifting 2 -o " +
                            tmp.path().string());
  EXPECT_EQ(r.code, 2) << r.output;
  std::ifstream is(tmp.path() / "run.json");
  const auto in = nlohmann::json::parse(is).at("inputs");
  EXPECT_EQ(in.at("dx_mm").get<double>(), 0.4);
  EXPECT_EQ(in.at("pbg_Pa").get<double>(), 0.0);
  EXPECT_EQ(in.at("shifting_over_tip_speed").get<double>(), 2.0);  // given, so not quick's 1
  EXPECT_TRUE(in.at("tensile_instability_control").get<bool>());
  EXPECT_TRUE(in.at("hold_free_volume").get<bool>());
  EXPECT_EQ(in.at("density_diffusion_delta").get<double>(), 0.1);
  EXPECT_EQ(in.at("max_density_deviation").get<double>(), 0.25);
  EXPECT_EQ(in.at("tol").get<double>(), 0.1);
  EXPECT_EQ(in.at("characteristic_runs").at("C15").at("spin_up_rev").get<double>(), 0.0);  // quick spins nothing up
  EXPECT_EQ(in.at("characteristic_runs").at("C15").at("max_rev").get<double>(), 0.5);
}

namespace {
// The settings of a campaign with nothing cached (--cached-only fails at the first point; run.json still records
// what the campaign ran with).
nlohmann::json campaign_inputs(const std::string& args) {
  TempDir tmp;
  const auto r = run_tsesim("-q calibrate --machine nano16 --cached-only --cache " + (tmp.path() / "runs").string() +
                            " " + args + " --output " + (tmp.path() / "library.json").string() + " -o " +
                            tmp.path().string());
  EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
  std::ifstream is(tmp.path() / "run.json");
  return nlohmann::json::parse(is).at("inputs");
}
}  // namespace

TEST(CalibCli, TheLibrarysCommandNarrowedToOneElementIgnoresTheOthersSettings) {
  // What docs/guide/calibrate.md does to rerun one element: its --element-* options for K30 and K60 are idle, not errors.
  TempDir tmp;
  const auto r = run_tsesim("calibrate --machine nano16 --cached-only --cache " + (tmp.path() / "runs").string() +
                                " --elements C15 --element-points K60=2 --element-mixing-rev K30=5 --output " +
                                (tmp.path() / "library.json").string() + " -o " +
                                tmp.path().string());
  EXPECT_EQ(r.code, 2) << r.output;  // --cached-only with nothing cached
  EXPECT_NE(r.output.find("--element-points K60: ignored, the element is not simulated in this campaign"),
            std::string::npos)
      << r.output;
  std::ifstream is(tmp.path() / "run.json");
  const auto runs = nlohmann::json::parse(is).at("inputs").at("characteristic_runs");
  EXPECT_EQ(runs.size(), 1u);
  EXPECT_TRUE(runs.contains("C15"));
}

TEST(CalibCli, TheDefaultsAreTheLibrarysNumericsAndNumericsThesisKeepsTheElementRunsOwn) {
  const auto lib = campaign_inputs("--elements C15,K30");
  EXPECT_EQ(lib.at("numerics"), "library");
  EXPECT_EQ(lib.at("pbg_Pa").get<double>(), 0.0);
  EXPECT_TRUE(lib.at("tensile_instability_control").get<bool>());
  EXPECT_EQ(lib.at("shifting_over_tip_speed").get<double>(), 1.0);
  EXPECT_TRUE(lib.at("hold_free_volume").get<bool>());
  EXPECT_EQ(lib.at("density_diffusion_delta").get<double>(), 0.1);
  EXPECT_EQ(lib.at("max_density_deviation").get<double>(), 0.25);
  EXPECT_EQ(lib.at("tol_abs_vstar").get<double>(), 1e-3);
  // A conveying element spins up 2 rev within a limit one revolution past it; a kneading block, whose V* and P*
  // hardly drift, keeps the campaign's limit and no spin-up.
  EXPECT_EQ(lib.at("characteristic_runs").at("C15").at("spin_up_rev").get<double>(), 2.0);
  EXPECT_EQ(lib.at("characteristic_runs").at("C15").at("max_rev").get<double>(), 3.0);
  EXPECT_EQ(lib.at("characteristic_runs").at("K30").at("spin_up_rev").get<double>(), 0.0);
  EXPECT_EQ(lib.at("characteristic_runs").at("K30").at("max_rev").get<double>(), 2.0);
  EXPECT_EQ(lib.at("dx_mm").get<double>(), 0.15);  // Bauer 2016's spacing either way
  EXPECT_TRUE(lib.at("warm_start").get<bool>());    // one spin-up per element
  EXPECT_FALSE(campaign_inputs("--elements C15 --no-warm-start").at("warm_start").get<bool>());
  EXPECT_TRUE(campaign_inputs("--elements C15 --quick").at("warm_start").get<bool>());

  // A given option wins over the preset: an explicit limit holds, and a spin-up given applies to every element.
  const auto given = campaign_inputs("--elements C15,K30 --dx-mm 0.6 --no-tensile-control --shifting 0 --spin-up-rev 1 --max-rev 4");
  EXPECT_FALSE(given.at("tensile_instability_control").get<bool>());
  EXPECT_EQ(given.at("shifting_over_tip_speed").get<double>(), 0.0);
  EXPECT_EQ(given.at("characteristic_runs").at("K30").at("spin_up_rev").get<double>(), 1.0);
  EXPECT_EQ(given.at("characteristic_runs").at("C15").at("max_rev").get<double>(), 4.0);

  const auto thesis = campaign_inputs("--elements C15 --dx-mm 0.6 --numerics thesis");
  EXPECT_LT(thesis.at("pbg_Pa").get<double>(), 0.0);  // Table 3.2's value of each element
  EXPECT_FALSE(thesis.at("tensile_instability_control").get<bool>());
  EXPECT_EQ(thesis.at("shifting_over_tip_speed").get<double>(), 0.0);
  EXPECT_FALSE(thesis.at("hold_free_volume").get<bool>());
  EXPECT_EQ(thesis.at("density_diffusion_delta").get<double>(), 0.0);
  EXPECT_EQ(thesis.at("characteristic_runs").at("C15").at("spin_up_rev").get<double>(), 0.0);
  EXPECT_EQ(thesis.at("characteristic_runs").at("C15").at("max_rev").get<double>(), 2.0);
  EXPECT_FALSE(thesis.at("warm_start").get<bool>());  // each run from rest, as Bauer 2016's runs
}

TEST(CalibCli, LibraryCommandPrintsTheTableAndTheTrendChecks) {
  TempDir tmp;
  const fs::path lib = std::string(TSESIM_SOURCE_DIR) + "/tests/onedmodel/data/test_library.json";
  const auto r = run_tsesim("library " + lib.string(), "2>&1");
  EXPECT_EQ(r.code, 0) << r.output;
  for (const char* s : {"C15-LH", "A1 grows with pitch", "A2 falls with pitch", "the smaller gap raises A2 and B2",
                        "flow-neutral elements pass through the origin", "power slope B2/B1 = A2 (Stokes reciprocity)"})
    EXPECT_NE(r.output.find(s), std::string::npos) << s << "\n" << r.output;
  const auto j = run_tsesim("library --json " + lib.string(), "2>/dev/null");
  EXPECT_EQ(j.code, 0);
  EXPECT_EQ(nlohmann::json::parse(j.output).size(), 5u);
  const fs::path bad = tmp.path() / "bad.json";
  std::ofstream(bad) << R"({"schema": "tsesim-element-library/1", "machine": {}, "elements": []})";
  const auto b = run_tsesim("library " + bad.string());
  EXPECT_EQ(b.code, 2) << b.output;
  EXPECT_NE(b.output.find("bad.json"), std::string::npos) << b.output;
}

namespace {
nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}
}  // namespace

TEST(CalibCli, NumericalErrorsFromAConvergenceStudyGoBesideTheStatisticalOnesAndAStudyThatDoesNotFitIsRefused) {
  // C15 at 0.5 mm, refitted from the shipped runs; the study is made from that library at three
  // spacings (its values shifted by made-up amounts at the other two), so that its series has the library's numerics.
  TempDir tmp;
  const std::string any = "-q calibrate --machine nano16 --points 3 --extra-points 0 --spin-up-rev 0 "
                          "--cached-only --cache " + (tmp.path() / "runs").string();
  const std::string calibrate = any + " --elements C15";
  const auto base = run_tsesim(calibrate + " --dx-mm 0.5 --output " + (tmp.path() / "base.json").string() + " -o " +
                               (tmp.path() / "plots").string());
  ASSERT_EQ(base.code, 0) << base.output;
  std::string series;
  for (const double dx : {0.5, 0.35, 0.25}) {
    auto lib = read_json(tmp.path() / "base.json");
    auto& e = lib["elements"][0];
    e["provenance"]["dx_mm"] = dx;
    e["provenance"]["settings"]["dx_mm"] = dx;
    e["characteristic"]["A1"] = e["characteristic"]["A1"].get<double>() * (1.0 - 0.1 * (0.5 - dx));
    const fs::path file = tmp.path() / fmt::format("at_{}.json", dx);
    std::ofstream(file) << lib.dump();
    series += (series.empty() ? "" : ",") + file.string();
  }
  const auto study = run_tsesim("-q convergence --element C15 --series gap=" + series + " -o " + (tmp.path() / "study").string());
  ASSERT_EQ(study.code, 0) << study.output;
  const std::string numerical = " --numerical-error " + (tmp.path() / "study" / "convergence.json").string();

  const fs::path with = tmp.path() / "with.json";
  const auto attached = run_tsesim(calibrate + " --dx-mm 0.5" + numerical + " --output " + with.string() + " -o " +
                                   (tmp.path() / "plots").string());
  ASSERT_EQ(attached.code, 0) << attached.output;
  const auto written = read_json(with);
  const auto& ch = written["elements"][0]["characteristic"];
  for (const char* c : {"A1", "A2", "B1", "B2"}) EXPECT_TRUE(ch.contains(std::string(c) + "_numerical_error")) << c;
  const auto shown = run_tsesim("library " + with.string());
  EXPECT_EQ(shown.code, 0) << shown.output;
  EXPECT_NE(shown.output.find(fmt::format("{:.4g} ± {:.2g} ± {:.2g}", ch["A1"].get<double>(), ch["A1_stderr"].get<double>(),
                                          ch["A1_numerical_error"].get<double>())),
            std::string::npos) << shown.output;
  EXPECT_NE(shown.output.find("C15: from study/convergence.json (series gap, C15), library at 0.5 mm, study at 0.5 mm"),
            std::string::npos) << shown.output;
  // The shipped library has no numerical errors and says so.
  const auto shipped = run_tsesim("library " + std::string(TSESIM_SOURCE_DIR) + "/configs/library/nano16.json");
  EXPECT_EQ(shipped.code, 0) << shipped.output;
  EXPECT_NE(shipped.output.find("not estimated: C10, C15, C15-LH"), std::string::npos) << shipped.output;

  // Refused, writing nothing: not a study (before any fit), a study of another spacing (0.625 mm against its 0.5).
  const fs::path refused = tmp.path() / "refused.json";
  const auto not_a_study = run_tsesim(calibrate + " --dx-mm 0.5 --numerical-error " + (tmp.path() / "base.json").string() +
                                      " --output " + refused.string() + " -o " + (tmp.path() / "refused").string());
  EXPECT_EQ(not_a_study.code, 2) << not_a_study.output;
  EXPECT_NE(not_a_study.output.find("base.json: /schema: expected \"tsesim-convergence/1\""), std::string::npos)
      << not_a_study.output;
  EXPECT_FALSE(fs::exists(tmp.path() / "refused"));
  const auto other_dx = run_tsesim(calibrate + " --dx-mm 0.6" + numerical + " --output " + refused.string() + " -o " +
                                   (tmp.path() / "plots").string());
  EXPECT_EQ(other_dx.code, 2) << other_dx.output;
  EXPECT_NE(other_dx.output.find("its nearest spacing 0.5 mm is more than 5 % from the library's 0.625 mm"),
            std::string::npos) << other_dx.output;
  EXPECT_FALSE(fs::exists(refused));
  const auto other_element = run_tsesim(any + " --elements C20 --dx-mm 0.5" + numerical + " --output " +
                                        refused.string() + " -o " + (tmp.path() / "plots").string());
  EXPECT_EQ(other_element.code, 2) << other_element.output;
  EXPECT_NE(other_element.output.find("a study of C15, which this campaign does not simulate"), std::string::npos)
      << other_element.output;
}

TEST(CalibCli, AFailedMirrorCheckWithEveryElementFittedSaysTheLibraryIsWrittenAndNamesNoMissingElement) {
  // C15 at 0.25 mm with the gap model is in the shipped run cache, its mirrored twin's runs are not: --check-mirror
  // fails for C15-LH, but C15-LH itself is derived from C15, so the library lacks no element.
  TempDir tmp;
  const auto r = run_tsesim("-q calibrate --machine nano16 --elements C15,C15-LH --points 3 --extra-points 0 "
                            "--dx-mm 0.25 --spin-up-rev 0 --gap-model --cached-only --check-mirror --cache " +
                            (tmp.path() / "runs").string() + " -o " + tmp.path().string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("C15-LH"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("library written"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("library written without"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(tmp.path() / "library.json"));
}
