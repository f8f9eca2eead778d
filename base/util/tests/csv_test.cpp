#include "jl2p/util/csv.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "jl2p/util/error.hpp"

namespace jl2p {
namespace {

std::string error_parsing(std::string_view text) {
  try {
    parse_numeric_csv(text, "t.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Csv, WriterAndReaderRoundTripDoublesExactly) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> value(-1e4, 1e4);
  std::ostringstream out;
  CsvWriter writer(out, {"time_s", "a", "b"}, {"units: seconds, radians"});
  std::vector<std::vector<double>> rows;
  for (int i = 0; i < 200; ++i) {
    rows.push_back({i * 0.01, value(rng), value(rng) * 1e-9});
    writer.row(rows.back());
  }
  const NumericTable table = parse_numeric_csv(out.str(), "mem");
  EXPECT_EQ(table.comments, std::vector<std::string>{"units: seconds, radians"});
  EXPECT_EQ(table.columns, (std::vector<std::string>{"time_s", "a", "b"}));
  ASSERT_EQ(table.rows.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(table.rows[i], rows[i]);  // bit-exact
  EXPECT_EQ(table.column_index("b"), 2u);
}

TEST(Csv, WriterRejectsARowOfTheWrongLength) {
  std::ostringstream out;
  CsvWriter writer(out, {"a", "b"});
  const std::vector<double> one = {1.0};
  EXPECT_THROW(writer.row(one), std::invalid_argument);
}

TEST(Csv, BadCellNamesLineColumnAndColumnName) {
  EXPECT_EQ(error_parsing("time_s,elbow\n0,0.5\n0.1, abc\n"),
            "t.csv:3:5: column 'elbow': 'abc' is not a finite number");
  EXPECT_EQ(error_parsing("a,b\n1,nan\n"), "t.csv:2:3: column 'b': 'nan' is not a finite number");
  EXPECT_EQ(error_parsing("a,b\n1,\n"), "t.csv:2:3: column 'b': '' is not a finite number");
  // A column name is printed and drawn: bytes that are not UTF-8 are refused where they are.
  EXPECT_EQ(error_parsing("a,el\xff"
                          "bow\n1,2\n"),
            "t.csv:1:3: column name: byte 2 is not valid UTF-8 text");
}

// A byte-order mark first (as spreadsheet programs write UTF-8 CSV) is skipped: the '#' line
// after it stays a comment instead of becoming a 3-column "header".
TEST(Csv, AByteOrderMarkIsSkipped) {
  const NumericTable table = parse_numeric_csv(
      "\xEF\xBB\xBF# jl2p motion, 12.5 fps, mm\ntime_s,a\n0,1\n0.08,2\n", "bom.csv");
  EXPECT_EQ(table.columns, (std::vector<std::string>{"time_s", "a"}));
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.comments.at(0), "jl2p motion, 12.5 fps, mm");
}

TEST(Csv, RowLengthAndEmptyFileAreReported) {
  EXPECT_EQ(error_parsing("a,b\n1,2,3\n"), "t.csv:2:1: row has 3 values, header has 2 columns");
  EXPECT_EQ(error_parsing("# only a comment\n"), "t.csv: no header line (empty CSV file)");
  EXPECT_EQ(error_parsing("a,,c\n"), "t.csv:1:3: empty column name in the header");
}

TEST(Csv, AcceptsWindowsLineEndingsAndBlankLines) {
  const NumericTable table = parse_numeric_csv("a,b\r\n\r\n1,+2\r\n3e2,-4.5\r\n", "w.csv");
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[0], (std::vector<double>{1, 2}));
  EXPECT_EQ(table.rows[1], (std::vector<double>{300, -4.5}));
}

TEST(Csv, MissingColumnIsNamed) {
  const NumericTable table = parse_numeric_csv("a\n1\n", "m.csv");
  try {
    table.column_index("time_s");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "m.csv: missing column 'time_s'");
  }
}

}  // namespace
}  // namespace jl2p
