// Results files as Python objects (columns.hpp).
#include "python/columns.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <sstream>
#include <vector>

#include <pybind11/numpy.h>

#include "core/base/error.hpp"

namespace bitsim::python {

namespace py = pybind11;

namespace {

enum class ColumnKind { whole, number, text };

// Columns bitsim's files write as counts (CsvWriter::count) and as text, by name. A column takes
// its type from its name, so that it has the same type in every run and in an empty table: read
// from its values, a float column whose values happen to be whole (a contact area that stays 0)
// would come as integers in one run and floats in the next.
const std::set<std::string, std::less<>> count_columns = {"step", "measured", "cutter", "blade", "row", "id",
                                                          "patches", "set", "flags", "steps"};
const std::set<std::string, std::less<>> text_columns = {"part", "role", "status", "folder", "error", "table"};

template <typename Number>
bool parses(const std::string& cell, Number& value) {
  const char* end = cell.data() + cell.size();
  const auto [stop, error] = std::from_chars(cell.data(), end, value);
  return error == std::errc() && stop == end;
}

// A count column is whole numbers unless a cell is empty (a set that failed); any other column
// is numbers (NaN where empty) unless a cell is not one (a swept text key, bit.template).
ColumnKind column_kind(const core::CsvTable& table, std::size_t column) {
  const std::string& name = table.header[column];
  if (text_columns.count(name) > 0) return ColumnKind::text;
  const bool counts = count_columns.count(name) > 0;
  ColumnKind kind = counts ? ColumnKind::whole : ColumnKind::number;
  for (const auto& row : table.rows) {
    const std::string& cell = row[column];
    std::int64_t whole = 0;
    double number = 0;
    if (cell.empty()) {
      kind = ColumnKind::number;
    } else if (!parses(cell, number)) {
      return ColumnKind::text;
    } else if (counts && !parses(cell, whole)) {
      kind = ColumnKind::number;
    }
  }
  return kind;
}

}  // namespace

py::dict table_columns(const core::CsvTable& table) {
  py::dict columns;
  const std::size_t rows = table.rows.size();
  for (std::size_t c = 0; c < table.header.size(); ++c) {
    const py::str name(table.header[c]);
    switch (column_kind(table, c)) {
      case ColumnKind::whole: {
        py::array_t<std::int64_t> values(static_cast<py::ssize_t>(rows));
        auto out = values.mutable_unchecked<1>();
        for (std::size_t r = 0; r < rows; ++r) parses(table.rows[r][c], out(static_cast<py::ssize_t>(r)));
        columns[name] = std::move(values);
        break;
      }
      case ColumnKind::number: {
        py::array_t<double> values(static_cast<py::ssize_t>(rows));
        auto out = values.mutable_unchecked<1>();
        for (std::size_t r = 0; r < rows; ++r) {
          double& value = out(static_cast<py::ssize_t>(r));
          if (!parses(table.rows[r][c], value)) value = std::numeric_limits<double>::quiet_NaN();
        }
        columns[name] = std::move(values);
        break;
      }
      case ColumnKind::text: {
        py::list values(rows);
        for (std::size_t r = 0; r < rows; ++r) values[r] = py::str(table.rows[r][c]);
        columns[name] = std::move(values);
        break;
      }
    }
  }
  return columns;
}

py::dict csv_columns(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  return table_columns(core::read_csv(in, source));
}

py::object python_value(const nlohmann::ordered_json& value) {
  return py::module_::import("json").attr("loads")(value.dump());
}

nlohmann::json json_value(const py::handle& value, const std::string& what) {
  std::string text;
  try {
    // allow_nan=False: NaN and infinity are no JSON, and bitsim's reader would refuse them less clearly.
    text = py::module_::import("json").attr("dumps")(value, py::arg("allow_nan") = false).cast<std::string>();
  } catch (py::error_already_set& e) {
    throw core::InputError(what + ": not a JSON value: " + std::string(py::str(e.value())));
  }
  return nlohmann::json::parse(text);
}

}  // namespace bitsim::python
