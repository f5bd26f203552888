#pragma once
// The "## Limits" table of a Markdown document: rows "| `name` | value | ... |", one per constant
// of the code, so a test can hold the docs to the code's single definitions.

#include <fstream>
#include <map>
#include <stdexcept>
#include <string>

namespace pace::test {

// name -> value of every row of the document's "## Limits" section whose first cell is a
// `backticked` name and whose second cell is a number. Throws when the file or the section is
// missing, or a value is not a number.
inline std::map<std::string, double> documented_limits(const std::string& markdown_path) {
  std::ifstream in(markdown_path);
  if (!in) throw std::runtime_error("cannot read " + markdown_path);
  std::map<std::string, double> limits;
  bool in_section = false, found = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) {
      in_section = line == "## Limits";
      found = found || in_section;
      continue;
    }
    if (!in_section || line.rfind("| `", 0) != 0) continue;
    const std::size_t name_end = line.find('`', 3);
    const std::size_t value_start = line.find('|', name_end);
    const std::size_t value_end = line.find('|', value_start + 1);
    if (name_end == std::string::npos || value_start == std::string::npos || value_end == std::string::npos)
      throw std::runtime_error(markdown_path + ": malformed limits row: " + line);
    const std::string value = line.substr(value_start + 1, value_end - value_start - 1);
    std::size_t used = 0;
    const double number = std::stod(value, &used);
    if (value.find_first_not_of(' ', used) != std::string::npos)
      throw std::runtime_error(markdown_path + ": limit value is not a plain number: " + line);
    limits[line.substr(3, name_end - 3)] = number;
  }
  if (!found) throw std::runtime_error(markdown_path + ": no \"## Limits\" section");
  return limits;
}

}  // namespace pace::test
