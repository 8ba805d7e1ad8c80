#include "objects/tsv_table.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "grasp/common/error.h"

namespace grasp::sim {
namespace {

std::vector<std::string> SplitTabs(const std::string& text) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t tab = text.find('\t', start);
    cells.push_back(text.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
    if (tab == std::string::npos) break;
    start = tab + 1;
  }
  return cells;
}

bool IsBlankOrComment(const std::string& line) {
  const std::size_t first = line.find_first_not_of(" \t");
  return first == std::string::npos || line[first] == '#';
}

}  // namespace

const std::string& TsvRow::Text(const std::string& column) const {
  return cells.at(static_cast<std::size_t>(table->column_index.at(column)));
}

double TsvRow::PositiveNumber(const std::string& column) const {
  const std::string& text = Text(column);
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) {
    Fail(column, text, "not a number");
  }
  if (value <= 0.0) Fail(column, text, "must be > 0");
  return value;
}

void TsvRow::Fail(const std::string& column, const std::string& value,
                  const std::string& problem) const {
  std::string where = table->file.string() + ":" + std::to_string(line);
  if (column != "id" && table->column_index.count("id") != 0) {
    where += " (id '" + Text("id") + "')";
  }
  throw InputError(where + ": column '" + column + "' value '" + value + "': " + problem);
}

TsvTable ReadTsv(const std::filesystem::path& file, std::span<const char* const> required) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open file");
  auto header = std::make_shared<TsvHeader>();
  header->file = file;
  TsvTable table;
  std::size_t num_columns = 0;
  int line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (IsBlankOrComment(line)) continue;
    std::vector<std::string> cells = SplitTabs(line);
    if (num_columns == 0) {
      num_columns = cells.size();
      for (std::size_t i = 0; i < cells.size(); ++i) {
        header->column_index[cells[i]] = static_cast<int>(i);
      }
      for (const char* column : required) {
        if (header->column_index.count(column) == 0) {
          throw InputError(file.string() + ":" + std::to_string(line_number) +
                           ": header has no column '" + column + "'");
        }
      }
      continue;
    }
    if (cells.size() != num_columns) {
      throw InputError(file.string() + ":" + std::to_string(line_number) + ": " +
                       std::to_string(cells.size()) + " tab-separated cells, the header has " +
                       std::to_string(num_columns) + " (line starts '" + line.substr(0, 40) + "')");
    }
    table.rows.push_back(TsvRow{header, line_number, std::move(cells)});
  }
  if (num_columns == 0) throw InputError(file.string() + ": empty file (no header line)");
  table.header = std::move(header);
  return table;
}

}  // namespace grasp::sim
