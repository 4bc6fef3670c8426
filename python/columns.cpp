// Results files as Python objects (columns.hpp).
#include "python/columns.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <vector>

#include <pybind11/numpy.h>

#include "core/base/error.hpp"

namespace bitsim::python {

namespace py = pybind11;

namespace {

enum class ColumnKind { whole, number, text };

bool parses_whole(const std::string& cell, std::int64_t& value) {
  const char* end = cell.data() + cell.size();
  const auto [stop, error] = std::from_chars(cell.data(), end, value);
  return error == std::errc() && stop == end;
}

bool parses_number(const std::string& cell, double& value) {
  const char* end = cell.data() + cell.size();
  const auto [stop, error] = std::from_chars(cell.data(), end, value);
  return error == std::errc() && stop == end;
}

ColumnKind column_kind(const core::CsvTable& table, std::size_t column) {
  ColumnKind kind = ColumnKind::whole;
  for (const auto& row : table.rows) {
    const std::string& cell = row[column];
    std::int64_t whole = 0;
    double number = 0;
    if (!cell.empty() && parses_whole(cell, whole)) continue;
    if (cell.empty() || parses_number(cell, number))
      kind = ColumnKind::number;
    else
      return ColumnKind::text;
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
        for (std::size_t r = 0; r < rows; ++r) parses_whole(table.rows[r][c], out(static_cast<py::ssize_t>(r)));
        columns[name] = std::move(values);
        break;
      }
      case ColumnKind::number: {
        py::array_t<double> values(static_cast<py::ssize_t>(rows));
        auto out = values.mutable_unchecked<1>();
        for (std::size_t r = 0; r < rows; ++r) {
          double& value = out(static_cast<py::ssize_t>(r));
          if (!parses_number(table.rows[r][c], value)) value = std::numeric_limits<double>::quiet_NaN();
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
