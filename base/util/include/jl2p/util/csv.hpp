// The one CSV format of jl2p: optional '#' comment lines (units, provenance), one header line
// of column names, then rows of finite numbers. Used for motions, trajectories and logs.
//
//   # jl2p joint trajectory; units: seconds, radians
//   time_s,shoulder_pitch,elbow
//   0,0.1,-0.25
#pragma once

#include <filesystem>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace jl2p {

// Shortest text that reads back to exactly `value` ("0.1", "-2.5e-07").
std::string format_number(double value);

class CsvWriter {
 public:
  // Writes the comment lines (each prefixed "# ") and the header.
  CsvWriter(std::ostream& out, std::vector<std::string> columns,
            const std::vector<std::string>& comments = {});
  // One row; its size must match the header (std::invalid_argument otherwise).
  void row(std::span<const double> values);
  std::size_t column_count() const { return columns_.size(); }

 private:
  std::ostream& out_;
  std::vector<std::string> columns_;
  std::string line_;  // reused between rows
};

struct NumericTable {
  std::vector<std::string> comments;  // without the leading "# "
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;

  // Index of a column; InputError naming `source` if absent.
  std::size_t column_index(std::string_view name) const;
  bool has_column(std::string_view name) const;
  std::string source;  // file name, for messages
};

// Reads a CSV file of the format above. Every problem (missing file, no header, a row of the
// wrong length, a cell that is not a finite number) is an InputError naming file:line:column
// and the column.
NumericTable read_numeric_csv(const std::filesystem::path& path);
NumericTable parse_numeric_csv(std::string_view text, const std::string& source_name);

}  // namespace jl2p
