#pragma once
// A table of text cells written three ways: CSV for tools, Markdown for reports, aligned columns for the
// terminal. The scale-up and the equivalents table (tsesim scaleup, tsesim compare) share it.
#include <string>
#include <vector>

namespace tsesim::oned {

struct TextTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as long as the header

  std::string csv() const;       // cells with a comma or quote are quoted
  std::string markdown() const;
  std::string terminal() const;  // columns padded to their widest cell
};

}  // namespace tsesim::oned
