#pragma once
/// @file columns.hpp
/// @brief bitsim's results files as Python objects: a CSV table as a dict of columns, ready for
/// pandas.DataFrame, and JSON as Python's json module reads it.

#include <string>

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

#include "core/base/csv.hpp"

namespace bitsim::python {

/// {column name: values} in the header's order, each typed by what the column is, not by the
/// values of this table: counts (step, cutter, blade, set, ...) an int64 NumPy array, text
/// (part, role, status, ...) a list of str, any other a float64 array with NaN for empty cells
/// (a step the engine did not measure), or a list of str where a cell is no number (a swept
/// text key). A count column with an empty cell (a set that failed) is float64 too.
pybind11::dict table_columns(const core::CsvTable& table);

/// `text`, CSV with a header row, as table_columns; `source` names it in errors.
pybind11::dict csv_columns(const std::string& text, const std::string& source);

/// `value` as Python's json.loads gives it (dict, list, str, float, int, bool, None).
pybind11::object python_value(const nlohmann::ordered_json& value);

/// A Python object as JSON, as json.dumps takes it (numbers, str, bool, None, lists, dicts
/// with str keys). @throw InputError naming `what` for anything else (json.dumps' message).
nlohmann::json json_value(const pybind11::handle& value, const std::string& what);

}  // namespace bitsim::python
