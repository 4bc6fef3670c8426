// Writing and reading the CSV files of results and sweeps (csv.hpp).
#include "core/base/csv.hpp"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <fstream>
#include <istream>
#include <ostream>
#include <set>

#include "core/base/error.hpp"

namespace bitsim::core {

CsvWriter::CsvWriter(std::ostream& out, std::initializer_list<const char*> columns)
    : out_(out), columns_(columns.size()) {
  for (const char* column : columns) text(column);
  end_row();
}

CsvWriter::CsvWriter(std::ostream& out, const std::vector<std::string>& columns) : out_(out), columns_(columns.size()) {
  for (const std::string& column : columns) text(column);
  end_row();
}

CsvWriter& CsvWriter::number(double value) {
  if (value == 0) value = 0;  // -0 and 0 print alike
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  assert(result.ec == std::errc());
  return field(std::string_view(buffer, static_cast<std::size_t>(result.ptr - buffer)));
}

CsvWriter& CsvWriter::count(long long value) { return field(std::to_string(value)); }

CsvWriter& CsvWriter::text(std::string_view value) {
  if (value.find_first_of(",\"\r\n") == std::string_view::npos) return field(value);
  std::string quoted = "\"";
  for (const char c : value) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return field(quoted + "\"");
}

void CsvWriter::end_row_blank() {
  while (fields_ < columns_) field("");
  end_row();
}

void CsvWriter::end_row() {
  assert(fields_ == columns_);
  out_ << '\n';
  fields_ = 0;
}

CsvWriter& CsvWriter::field(std::string_view value) {
  if (fields_++ > 0) out_ << ',';
  out_ << value;
  return *this;
}

int CsvTable::column(std::string_view name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}

namespace {

// Splits the record that starts on the current line, reading further lines while a quoted
// field is open. Returns false at the end of the input.
bool read_record(std::istream& in, const std::string& source, int& line_number, std::vector<std::string>& fields) {
  fields.clear();
  std::string line;
  if (!std::getline(in, line)) return false;
  ++line_number;
  const int first_line = line_number;
  std::string field;
  bool quoted = false;   // inside a quoted field
  bool was_quoted = false;
  for (std::size_t i = 0;; ++i) {
    if (i == line.size()) {
      if (!quoted) break;
      // A line break inside quotes belongs to the field.
      if (!std::getline(in, line))
        throw InputError(source + ":" + std::to_string(first_line) + ": a quoted field is never closed");
      ++line_number;
      field += '\n';
      i = static_cast<std::size_t>(-1);
      continue;
    }
    const char c = line[i];
    if (quoted) {
      if (c != '"') {
        field += c;
      } else if (i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else {
        quoted = false;
      }
    } else if (c == ',') {
      fields.push_back(std::move(field));
      field.clear();
      was_quoted = false;
    } else if (c == '"' && field.empty() && !was_quoted) {
      quoted = was_quoted = true;
    } else if (c == '\r' && i + 1 == line.size()) {
      // CRLF line end
    } else {
      field += c;
    }
  }
  fields.push_back(std::move(field));
  return true;
}

bool blank(const std::vector<std::string>& fields) { return fields.size() == 1 && fields[0].empty(); }

// The header row: the first that is not blank, its names neither empty nor repeated.
std::vector<std::string> read_header(std::istream& in, const std::string& source, int& line_number) {
  std::vector<std::string> fields;
  while (read_record(in, source, line_number, fields) && blank(fields)) {
  }
  if (fields.empty() || blank(fields)) throw InputError(source + ": empty file (a header row was expected)");
  std::set<std::string> seen;
  for (const std::string& name : fields) {
    if (name.empty()) throw InputError(source + ":" + std::to_string(line_number) + ": an empty column name");
    if (!seen.insert(name).second)
      throw InputError(source + ":" + std::to_string(line_number) + ": column '" + name + "' appears twice");
  }
  return fields;
}

// Every row after the header, each as long as the header, given to `take`.
template <class Take>
void read_rows(std::istream& in, const std::string& source, int& line_number, std::size_t width, Take&& take) {
  std::vector<std::string> fields;
  while (read_record(in, source, line_number, fields)) {
    if (blank(fields)) continue;
    if (fields.size() != width)
      throw InputError(source + ":" + std::to_string(line_number) + ": " + std::to_string(fields.size()) +
                       " fields, the header has " + std::to_string(width));
    take(fields);
  }
}

}  // namespace

CsvTable read_csv(std::istream& in, const std::string& source) {
  CsvTable table;
  int line_number = 0;
  table.header = read_header(in, source, line_number);
  read_rows(in, source, line_number, table.header.size(),
            [&table](std::vector<std::string>& fields) { table.rows.push_back(fields); });
  return table;
}

CsvTable read_csv_columns(const std::string& path, const std::vector<std::string>& names) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  int line_number = 0;
  const std::vector<std::string> header = read_header(in, path, line_number);
  std::vector<std::size_t> kept;
  for (const std::string& name : names) {
    const auto at = std::find(header.begin(), header.end(), name);
    if (at == header.end()) throw InputError(path + ": no column " + name);
    kept.push_back(static_cast<std::size_t>(at - header.begin()));
  }
  CsvTable table;
  table.header = names;
  read_rows(in, path, line_number, header.size(), [&](const std::vector<std::string>& fields) {
    std::vector<std::string> row;
    row.reserve(kept.size());
    for (std::size_t k : kept) row.push_back(fields[k]);
    table.rows.push_back(std::move(row));
  });
  return table;
}

CsvTable read_csv_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  return read_csv(in, path);
}

}  // namespace bitsim::core
