#include "app/option_checks.hpp"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "common/output.hpp"

namespace tsesim::app::check {

namespace {

// The range as --help shows it after the type, in CLI11's words where it has them: "FLOAT:POSITIVE=150",
// "FLOAT:[1, 2]=1.2".
std::string help_words(const config::Range& r) {
  const bool has_lo = std::isfinite(r.lo), has_hi = std::isfinite(r.hi);
  if (!has_lo && !has_hi) return "FINITE";
  if (has_lo && !has_hi && r.lo == 0.0) return r.lo_open ? "POSITIVE" : "NONNEGATIVE";
  if (has_lo && has_hi && !r.lo_open && !r.hi_open) return fmt::format("[{:g}, {:g}]", r.lo, r.hi);
  return r.describe();
}

}  // namespace

CLI::Validator number(const config::Range& r) {
  const std::string expected = r.describe();
  return CLI::Validator(
      [r, expected](std::string& input) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(input, v)) return fmt::format("expected {}, found \"{}\"", expected, input);
        if (!r.contains(v)) return fmt::format("expected {}, found {}", expected, input);
        return {};
      },
      help_words(r));
}

const CLI::Validator OutputFolder(
    [](std::string& input) -> std::string {
      namespace fs = std::filesystem;
      std::error_code ec;
      const auto st = fs::status(input, ec);
      if (fs::exists(st) && !fs::is_directory(st))
        return fmt::format("{} exists and is not a folder; give a folder, or a path that does not exist yet", input);
      return {};
    },
    "FOLDER");

const CLI::Validator PlainName(
    [](std::string& input) -> std::string {
      if (input.empty() || safe_file_name(input) != input)
        return fmt::format("expected a plain name (letters, digits and \"-_.+=\", not starting with \".\"), found "
                           "\"{}\"",
                           input);
      return {};
    },
    "NAME");

}  // namespace tsesim::app::check
