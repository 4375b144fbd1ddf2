// bench_json: reads and edits JSON by JSON pointer for bench/run_benchmarks, so that the suite needs nothing
// beyond the project's own dependencies (no jq).
//   bench_json get FILE POINTER...        one line per pointer: numbers and strings bare, other values as JSON,
//                                         a missing value as null
//   bench_json set FILE POINTER=JSON...   FILE with each value replaced (or added), to stdout
// FILE may be - for stdin. Exit 2 with the reason on bad input.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

using nlohmann::json;

json read(const std::string& file) {
  if (file == "-") return json::parse(std::cin);
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot read");
  return json::parse(in);
}

std::string bare(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  // Full precision, so a value read back and written again is unchanged.
  return v.dump();
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (argc < 4 || (mode != "get" && mode != "set")) {
    std::fprintf(stderr, "usage: bench_json get FILE POINTER... | bench_json set FILE POINTER=JSON...\n");
    return 2;
  }
  try {
    json doc = read(argv[2]);
    for (int i = 3; i < argc; ++i) {
      const std::string arg = argv[i];
      if (mode == "get") {
        const json::json_pointer p(arg);
        std::cout << (doc.contains(p) ? bare(doc.at(p)) : "null") << "\n";
        continue;
      }
      const auto eq = arg.find('=');
      if (eq == std::string::npos) throw std::runtime_error(arg + ": expected POINTER=JSON");
      doc[json::json_pointer(arg.substr(0, eq))] = json::parse(arg.substr(eq + 1));
    }
    if (mode == "set") std::cout << doc.dump(2) << "\n";
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: bench_json %s %s: %s\n", mode.c_str(), argv[2], e.what());
    return 2;
  }
  return 0;
}
