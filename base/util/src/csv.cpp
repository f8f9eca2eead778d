#include "jl2p/util/csv.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "jl2p/util/error.hpp"
#include "jl2p/util/read_file.hpp"
#include "jl2p/util/utf8.hpp"

namespace jl2p {
namespace {

std::string_view trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r')) {
    text.remove_suffix(1);
  }
  return text;
}

std::string location(const std::string& source, std::size_t line, std::size_t column) {
  return source + ":" + std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace

std::string format_number(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

CsvWriter::CsvWriter(std::ostream& out, std::vector<std::string> columns,
                     const std::vector<std::string>& comments)
    : out_(out), columns_(std::move(columns)) {
  for (const auto& comment : comments) out_ << "# " << comment << "\n";
  for (std::size_t i = 0; i < columns_.size(); ++i) out_ << (i ? "," : "") << columns_[i];
  out_ << "\n";
}

void CsvWriter::row(std::span<const double> values) {
  if (values.size() != columns_.size()) {
    throw std::invalid_argument("CsvWriter::row: " + std::to_string(values.size()) +
                                " values for " + std::to_string(columns_.size()) + " columns");
  }
  line_.clear();
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) line_ += ',';
    line_ += format_number(values[i]);
  }
  line_ += '\n';
  out_ << line_;
}

bool NumericTable::has_column(std::string_view name) const {
  for (const auto& c : columns) {
    if (c == name) return true;
  }
  return false;
}

std::size_t NumericTable::column_index(std::string_view name) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return i;
  }
  throw InputError(source, "missing column '" + std::string(name) + "'");
}

namespace {

// The comma-separated cells of one line, trimmed, with the 1-based column where each starts.
struct CsvCells {
  std::vector<std::string_view> text;
  std::vector<std::size_t> columns;
};

CsvCells split_cells(std::string_view line) {
  CsvCells cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.text.push_back(trim(line.substr(start, comma - start)));
    cells.columns.push_back(start + 1);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}

// The header line's cells become the table's column names: non-empty UTF-8 text.
void add_header(const CsvCells& cells, const std::string& source_name, std::size_t line_number,
                NumericTable& table) {
  for (std::size_t i = 0; i < cells.text.size(); ++i) {
    if (cells.text[i].empty()) {
      throw InputError(location(source_name, line_number, cells.columns[i]),
                       "empty column name in the header");
    }
    // A name is printed and drawn (joint names in plots): it must be text.
    check_utf8(cells.text[i],
               location(source_name, line_number, cells.columns[i]) + ": column name");
    table.columns.emplace_back(cells.text[i]);
  }
}

// A data line: one finite number per header column.
std::vector<double> parse_row(const CsvCells& cells, const NumericTable& table,
                              const std::string& source_name, std::size_t line_number) {
  if (cells.text.size() != table.columns.size()) {
    throw InputError(location(source_name, line_number, 1),
                     "row has " + std::to_string(cells.text.size()) + " values, header has " +
                         std::to_string(table.columns.size()) + " columns");
  }
  std::vector<double> row(cells.text.size());
  for (std::size_t i = 0; i < cells.text.size(); ++i) {
    const std::string_view cell = cells.text[i];
    const char* first = cell.data();
    const char* last = cell.data() + cell.size();
    if (!cell.empty() && *first == '+') ++first;
    const auto result = std::from_chars(first, last, row[i]);
    if (cell.empty() || result.ec != std::errc() || result.ptr != last || !std::isfinite(row[i])) {
      throw InputError(location(source_name, line_number, cells.columns[i]) + ": column '" +
                           table.columns[i] + "'",
                       "'" + std::string(cell) + "' is not a finite number");
    }
  }
  return row;
}

}  // namespace

NumericTable parse_numeric_csv(std::string_view text, const std::string& source_name) {
  NumericTable table;
  table.source = source_name;
  // A UTF-8 byte-order mark (what spreadsheet programs put first) is not part of the header.
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  std::size_t line_number = 0;
  bool have_header = false;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
    ++line_number;
    const std::string_view content = trim(line);
    if (content.empty()) continue;
    if (content.front() == '#') {
      if (!have_header) table.comments.emplace_back(trim(content.substr(1)));
      continue;
    }
    const CsvCells cells = split_cells(line);
    if (!have_header) {
      add_header(cells, source_name, line_number, table);
      have_header = true;
      continue;
    }
    table.rows.push_back(parse_row(cells, table, source_name, line_number));
  }
  if (!have_header) throw InputError(source_name, "no header line (empty CSV file)");
  return table;
}

NumericTable read_numeric_csv(const std::filesystem::path& path) {
  return parse_numeric_csv(read_file(path), path.string());
}

}  // namespace jl2p
