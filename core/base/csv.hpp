#pragma once
/// @file csv.hpp
/// @brief CSV files as results and sweeps write them and as sweeps read them back: comma
/// separated, one header row, RFC 4180 quoting ("a,b" and "say ""x""") for text that needs it,
/// numbers in the shortest form that reads back to the same double (std::to_chars, so the
/// locale never changes a decimal point).

#include <cstddef>
#include <initializer_list>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace bitsim::core {

/// Writes one CSV file: the header on construction, then rows whose field count is checked
/// (assert) against the header's.
class CsvWriter {
public:
  CsvWriter(std::ostream& out, std::initializer_list<const char*> columns);
  CsvWriter(std::ostream& out, const std::vector<std::string>& columns);

  CsvWriter& number(double value);     ///< -0 prints as 0
  CsvWriter& count(long long value);
  CsvWriter& text(std::string_view value);  ///< quoted when it holds a comma, quote or line break
  void end_row();
  /// Ends the row with its remaining fields empty (values not known).
  void end_row_blank();

private:
  CsvWriter& field(std::string_view value);

  std::ostream& out_;
  std::size_t columns_ = 0;
  std::size_t fields_ = 0;
};

/// A CSV file read whole: its header and its rows, every row as long as the header.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  /// The index of `column` in the header, or -1.
  int column(std::string_view name) const;
};

/// Reads a CSV file with a header row. Blank lines are skipped; a line may end in CRLF.
/// @throw InputError "<source>: line N: ..." for an unterminated quote, a row whose field count
///        differs from the header's, an empty or repeated header name, or a file with no header.
CsvTable read_csv(std::istream& in, const std::string& source);

/// read_csv on a file. @throw InputError naming `path` when it cannot be opened.
CsvTable read_csv_file(const std::string& path);

/// The columns `names` of the CSV file `path` alone, in that order, the rest of each row dropped as
/// it is read: for files too large to hold whole (a long run's cutters.csv).
/// @throw InputError as read_csv_file, and naming a column the header does not have.
CsvTable read_csv_columns(const std::string& path, const std::vector<std::string>& names);

}  // namespace bitsim::core
