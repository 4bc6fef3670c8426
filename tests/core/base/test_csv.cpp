// CSV writing and reading (core/base/csv.hpp): what is written reads back field for field.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/base/csv.hpp"
#include "core/base/error.hpp"
#include "tests/core/test_support.hpp"

namespace bitsim::core {
namespace {

TEST(Csv, TextThatNeedsQuotesReadsBackAsWritten) {
  std::ostringstream out;
  {
    CsvWriter csv(out, {"name", "value", "note"});
    csv.text("plain").number(0.1).text("a, b");
    csv.end_row();
    csv.text("say \"x\"").number(-0.0).text("two\nlines");
    csv.end_row();
  }
  EXPECT_EQ(out.str(), "name,value,note\nplain,0.1,\"a, b\"\n\"say \"\"x\"\"\",0,\"two\nlines\"\n");
  std::istringstream in(out.str());
  const CsvTable table = read_csv(in, "t.csv");
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[0], (std::vector<std::string>{"plain", "0.1", "a, b"}));
  EXPECT_EQ(table.rows[1], (std::vector<std::string>{"say \"x\"", "0", "two\nlines"}));
  EXPECT_EQ(table.column("note"), 2);
  EXPECT_EQ(table.column("missing"), -1);
}

// Chosen columns, in the order asked, read as the whole file reads them; a column not there named.
TEST(Csv, ChosenColumnsReadAsTheWholeFile) {
  const test::TempDir dir;
  const std::string path = (dir.path() / "t.csv").string();
  {
    std::ofstream out(path);
    CsvWriter csv(out, {"a", "b", "c"});
    for (int i = 0; i < 3; ++i) {
      csv.number(i).text(i == 1 ? "x, \"y\"" : "z").number(10 * i);
      csv.end_row();
    }
  }
  const CsvTable whole = read_csv_file(path), chosen = read_csv_columns(path, {"c", "b"});
  EXPECT_EQ(chosen.header, (std::vector<std::string>{"c", "b"}));
  ASSERT_EQ(chosen.rows.size(), whole.rows.size());
  for (std::size_t r = 0; r < whole.rows.size(); ++r)
    EXPECT_EQ(chosen.rows[r], (std::vector<std::string>{whole.rows[r][2], whole.rows[r][1]}));
  try {
    read_csv_columns(path, {"d"});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": no column d");
  }
}

TEST(Csv, NumbersReadBackToTheSameDouble) {
  std::ostringstream out;
  const double values[] = {1.0 / 3.0, 1e-300, 123456789.123456789, -2.5e17};
  {
    CsvWriter csv(out, {"x"});
    for (const double v : values) {
      csv.number(v);
      csv.end_row();
    }
  }
  std::istringstream in(out.str());
  const CsvTable table = read_csv(in, "n.csv");
  ASSERT_EQ(table.rows.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(std::stod(table.rows[i][0]), values[i]);
}

TEST(Csv, CrlfLineEndsAndBlankLinesAreAccepted) {
  std::istringstream in("a,b\r\n1,2\r\n\r\n3,\r\n");
  const CsvTable table = read_csv(in, "w.csv");
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[0], (std::vector<std::string>{"1", "2"}));
  EXPECT_EQ(table.rows[1], (std::vector<std::string>{"3", ""}));
}

void expect_input_error(const std::string& text, const std::string& message) {
  std::istringstream in(text);
  try {
    read_csv(in, "bad.csv");
    ADD_FAILURE() << "no error for: " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

TEST(Csv, MalformedFilesNameTheLine) {
  expect_input_error("a,b\n1,2\n3\n", "bad.csv:3: 1 fields, the header has 2");
  expect_input_error("a,b\n\"1,2\n", "bad.csv:2: a quoted field is never closed");
  expect_input_error("a,a\n", "bad.csv:1: column 'a' appears twice");
  expect_input_error("a,,b\n", "bad.csv:1: an empty column name");
  expect_input_error("\n\n", "bad.csv: empty file (a header row was expected)");
}

}  // namespace
}  // namespace bitsim::core
