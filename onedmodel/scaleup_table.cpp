#include "onedmodel/scaleup_table.hpp"

#include <algorithm>

namespace tsesim::oned {

namespace {

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// Characters on screen: UTF-8 continuation bytes (σ, —) do not take a column.
std::size_t display_width(const std::string& s) {
  return static_cast<std::size_t>(
      std::count_if(s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

std::string joined(const std::vector<std::string>& cells, const std::string& sep, std::string (*cell)(const std::string&)) {
  std::string s;
  for (std::size_t k = 0; k < cells.size(); ++k) s += (k ? sep : "") + cell(cells[k]);
  return s;
}

// A "|" inside a cell would end it.
std::string markdown_cell(const std::string& s) {
  std::string m;
  for (char c : s) m += c == '|' ? std::string("\\|") : std::string(1, c);
  return m;
}

}  // namespace

std::string TextTable::csv() const {
  std::string s = joined(header, ",", csv_cell) + "\n";
  for (const auto& r : rows) s += joined(r, ",", csv_cell) + "\n";
  return s;
}

std::string TextTable::markdown() const {
  std::string s = "| " + joined(header, " | ", markdown_cell) + " |\n|";
  for (std::size_t k = 0; k < header.size(); ++k) s += " --- |";
  s += "\n";
  for (const auto& r : rows) s += "| " + joined(r, " | ", markdown_cell) + " |\n";
  return s;
}

std::string TextTable::terminal() const {
  std::vector<std::size_t> width(header.size(), 0);
  const auto widen = [&](const std::vector<std::string>& r) {
    for (std::size_t k = 0; k < r.size(); ++k) width[k] = std::max(width[k], display_width(r[k]));
  };
  widen(header);
  for (const auto& r : rows) widen(r);
  const auto line = [&](const std::vector<std::string>& r) {
    std::string s;
    for (std::size_t k = 0; k < r.size(); ++k)
      s += r[k] + std::string(k + 1 < r.size() ? width[k] - display_width(r[k]) + 2 : 0, ' ');
    return s + "\n";
  };
  std::string s = line(header);
  for (const auto& r : rows) s += line(r);
  return s;
}

}  // namespace tsesim::oned
