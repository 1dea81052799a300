#include "bioloco/io/CsvTable.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "bioloco/io/NameList.h"
#include "bioloco/io/AtomicFile.h"
#include "bioloco/io/InputError.h"
#include "bioloco/io/InputFile.h"

namespace bioloco {

void CsvTable::addRow(const std::vector<double>& values) {
  if (values.size() != columns_.size())
    throw std::invalid_argument("CsvTable: row has " + std::to_string(values.size()) + " values, expected " +
                                std::to_string(columns_.size()));
  data_.insert(data_.end(), values.begin(), values.end());
}

std::string CsvTable::toString(int digits) const {
  std::string out;
  for (std::size_t j = 0; j < columns_.size(); ++j) out += (j ? "," : "") + columns_[j];
  out += '\n';
  char buf[64];
  for (std::size_t i = 0; i < rows(); ++i) {
    for (std::size_t j = 0; j < columns_.size(); ++j) {
      std::snprintf(buf, sizeof buf, "%.*g", digits, at(i, j));
      if (j) out += ',';
      out += buf;
    }
    out += '\n';
  }
  return out;
}

void CsvTable::write(const std::string& path, int digits) const { writeFileAtomically(path, toString(digits)); }

CsvTable CsvTable::parse(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw InputError(source + ":1: empty CSV file (expected a header line)");
  std::vector<std::string> cols;
  {
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
      cols.push_back(cell);
    }
  }
  CsvTable t(cols);
  t.source_ = source;
  int lineNo = 1;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty() || line == "\r") continue;
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> row;
    while (std::getline(ss, cell, ',')) {
      std::size_t used = 0;
      double x = 0;
      try {
        x = std::stod(cell, &used);
      } catch (...) {
        used = 0;
      }
      if (used == 0)
        throw InputError(source + ":" + std::to_string(lineNo) + ": column '" +
                         (row.size() < cols.size() ? cols[row.size()] : std::string("?")) + "': not a number: '" +
                         cell + "'");
      row.push_back(x);
    }
    if (row.size() != cols.size())
      throw InputError(source + ":" + std::to_string(lineNo) + ": " + std::to_string(row.size()) +
                       " values, expected " + std::to_string(cols.size()));
    t.addRow(row);
    t.lines_.push_back(static_cast<std::size_t>(lineNo));
  }
  return t;
}

std::string CsvTable::where(std::size_t row, std::size_t column) const {
  const std::string name = "column '" + (column < columns_.size() ? columns_[column] : std::string("?")) + "'";
  if (source_.empty()) return "row " + std::to_string(row + 1) + ": " + name;
  return source_ + ":" + std::to_string(lineOf(row)) + ": " + name;
}

void CsvTable::requireFinite() const {
  for (std::size_t i = 0; i < rows(); ++i)
    for (std::size_t j = 0; j < columns_.size(); ++j) {
      const double x = at(i, j);
      if (std::isfinite(x)) continue;
      throw InputError(where(i, j) + ": non-finite value " + (std::isnan(x) ? "nan" : x > 0 ? "inf" : "-inf") +
                       " (data row " + std::to_string(i + 1) + "); refusing to use a table with NaN or infinity");
    }
}

CsvTable CsvTable::read(const std::string& path) {
  return parse(readInputFile(path, InputFileKind::kCsv), path);
}

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t j = 0; j < columns_.size(); ++j)
    if (columns_[j] == name) return j;
  throw InputError((source_.empty() ? std::string("CSV") : source_) + ": missing column '" + name +
                   "'; columns: " + joinNames(columns_));
}

}  // namespace bioloco
