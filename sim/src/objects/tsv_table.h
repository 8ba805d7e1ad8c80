#pragma once
// Private helper of the object loaders: a tab-separated table with a header line, and rows that
// report errors naming the file, line, column and value.

#include <filesystem>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace grasp::sim {

// The file name and column names of a table, shared by its rows.
struct TsvHeader {
  std::filesystem::path file;
  std::map<std::string, int> column_index;
};

// One data line of a TsvTable.
struct TsvRow {
  std::shared_ptr<const TsvHeader> table;
  int line = 0;  // 1-based line number in the file
  std::vector<std::string> cells;

  // The cell of `column` (which must be one of the table's required columns).
  const std::string& Text(const std::string& column) const;
  // The cell of `column` parsed as a finite number > 0; throws InputError otherwise.
  double PositiveNumber(const std::string& column) const;
  // Throws InputError "<file>:<line>: column '<column>' value '<value>': <problem>".
  [[noreturn]] void Fail(const std::string& column, const std::string& value,
                         const std::string& problem) const;
};

struct TsvTable {
  std::shared_ptr<const TsvHeader> header;
  std::vector<TsvRow> rows;
};

// Reads `file`; blank lines and lines starting with '#' are skipped. The first other line is the
// header and must name every column in `required`; every data line must have as many cells as
// the header. Throws InputError naming the file (and line) otherwise.
TsvTable ReadTsv(const std::filesystem::path& file, std::span<const char* const> required);

}  // namespace grasp::sim
