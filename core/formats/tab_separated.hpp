#pragma once
// Tab-separated tables (the calibration files): a line's cells.
#include <sstream>
#include <string>
#include <vector>

namespace sms {

inline std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, '\t')) cells.push_back(cell);
  return cells;
}

}  // namespace sms
