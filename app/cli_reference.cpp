#include "app/cli_reference.hpp"

#include <fmt/format.h>

namespace tsesim::app {
namespace {

// A table cell: pipes escaped, line breaks as spaces.
std::string cell(std::string text) {
  std::string out;
  for (char ch : text) {
    if (ch == '|') out += "\\|";
    else if (ch == '\n') out += ' ';
    else out += ch;
  }
  return out;
}

std::string code(const std::string& text) { return text.empty() ? "" : "`" + text + "`"; }

// CLI11's type name is "TYPE" followed by the checks' words ("FLOAT:POSITIVE"); a flag takes no value.
std::pair<std::string, std::string> type_and_range(const CLI::Option& o) {
  if (o.get_items_expected_max() == 0) return {"flag", ""};
  const std::string full = o.get_type_name();
  const auto colon = full.find(':');
  if (colon == std::string::npos) return {full, ""};
  return {full.substr(0, colon), full.substr(colon + 1)};
}

std::string options_table(const CLI::App& app) {
  const auto options = app.get_options([&](const CLI::Option* o) {
    return o != app.get_help_ptr() && o != app.get_help_all_ptr() && !o->get_group().empty();
  });
  if (options.empty()) return "No options.\n";
  std::string out = "| Option | Type | Default | Range | Description |\n|---|---|---|---|---|\n";
  for (const CLI::Option* o : options) {
    const auto [type, range] = type_and_range(*o);
    const std::string def = o->get_required()                        ? "required"
                            : type == "flag" && o->get_default_str().empty() ? "off"
                                                                             : code(o->get_default_str());
    out += fmt::format("| {} | {} | {} | {} | {} |\n", code(o->get_name(false, true)), cell(type), cell(def),
                       cell(range), cell(o->get_description()));
  }
  return out;
}

void describe_commands(const CLI::App& app, const std::string& path, std::string& out) {
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App* s) { return !s->get_group().empty(); })) {
    const std::string name = path + " " + sub->get_name();
    out += fmt::format("\n## `{}`\n\n{}\n\n{}", name, sub->get_description(), options_table(*sub));
    describe_commands(*sub, name, out);
  }
}

}  // namespace

std::string cli_reference_markdown(const CLI::App& root) {
  std::string out =
      "# Command-line reference\n\n"
      "Every command of `tsesim` with its options: the value's type, its default, the range it must lie in and the "
      "help text. This page is printed by the program itself (`tsesim reference --markdown > docs/reference/cli.md`); "
      "a test fails when it differs from what the program prints.\n\n"
      "Usage: `tsesim [global options] COMMAND [options]`\n\n## Global options\n\n" +
      options_table(root);
  describe_commands(root, "tsesim", out);
  return out;
}

}  // namespace tsesim::app
