// The parameter sets of a sweep and their shares (parameter_sets.hpp).
#include "core/config/parameter_sets.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "core/base/csv.hpp"
#include "core/base/error.hpp"
#include "core/base/text.hpp"
#include "core/config/config.hpp"

namespace bitsim::core {
namespace {

std::string trimmed(const std::string& text) {
  std::size_t begin = 0, end = text.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(text[begin]))) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(text[end - 1]))) --end;
  return text.substr(begin, end - begin);
}

// A number with an optional unit after it ("0.2mm", "120 rpm", "-3"); false when `text` does
// not start with a number.
bool split_number(const std::string& text, double& value, std::string& unit) {
  const char* begin = text.c_str();
  char* end = nullptr;
  value = std::strtod(begin, &end);
  if (end == begin || !std::isfinite(value)) return false;
  unit = trimmed(std::string(end));
  return true;
}

// `value` rounded to 12 significant digits, in the shortest text that reads back to that: the
// steps of a range land on the decimal values a user expects (0.30000000000000004 -> 0.3).
std::string number_text(double value) {
  char rounded[32];
  std::snprintf(rounded, sizeof rounded, "%.12g", value);
  value = std::strtod(rounded, nullptr);
  if (value == 0) value = 0;  // no "-0"
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

std::vector<std::string> range_values(const std::string& list, const std::string& argument) {
  const std::size_t first = list.find(':');
  const std::size_t second = list.find(':', first + 1);
  const auto bad = [&argument](const std::string& why) {
    return InputError("--grid " + argument + ": " + why + " (a range is start:stop:count, e.g. 60:180:5)");
  };
  if (second == std::string::npos || list.find(':', second + 1) != std::string::npos)
    throw bad("expected three fields");
  double start = 0, stop = 0, count_value = 0;
  std::string start_unit, stop_unit, count_unit;
  if (!split_number(list.substr(0, first), start, start_unit)) throw bad("start is not a number");
  if (!split_number(list.substr(first + 1, second - first - 1), stop, stop_unit)) throw bad("stop is not a number");
  if (!split_number(list.substr(second + 1), count_value, count_unit) || !count_unit.empty() ||
      count_value != std::floor(count_value))
    throw bad("count is not a whole number");
  if (!stop_unit.empty() && stop_unit != start_unit)
    throw bad("start and stop have different units ('" + start_unit + "', '" + stop_unit + "')");
  if (count_value < 1) throw bad("count must be at least 1");
  if (count_value == 1 && start != stop) throw bad("a count of 1 needs start = stop");
  if (count_value > 1e6) throw bad("count is too large");
  const auto count = static_cast<std::size_t>(count_value);
  std::vector<std::string> values;
  for (std::size_t i = 0; i < count; ++i) {
    const double value = count == 1 ? start : start + (stop - start) * static_cast<double>(i) / (count - 1.0);
    values.push_back(number_text(value) + start_unit);
  }
  return values;
}

}  // namespace

ParameterAxis parse_grid_axis(const std::string& argument) {
  const std::size_t equals = argument.find('=');
  if (equals == std::string::npos)
    throw InputError("--grid " + argument + ": expected KEY=LIST, e.g. motion.rpm=60,120,180");
  ParameterAxis axis;
  axis.key = trimmed(argument.substr(0, equals));
  const std::string list = trimmed(argument.substr(equals + 1));
  if (axis.key.empty()) throw InputError("--grid " + argument + ": the key is empty");
  if (list.empty()) throw InputError("--grid " + argument + ": no values");
  if (list.find(':') != std::string::npos) {
    axis.values = range_values(list, argument);
    return axis;
  }
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = list.find(',', begin);
    const std::string value = trimmed(list.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin));
    if (value.empty()) throw InputError("--grid " + argument + ": an empty value in the list");
    axis.values.push_back(value);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return axis;
}

std::vector<std::string> ParameterSet::overrides() const {
  std::vector<std::string> result;
  for (const auto& [key, value] : values) result.push_back(key + "=" + value);
  return result;
}

std::string ParameterSet::description() const {
  std::string text;
  for (const auto& [key, value] : values) text += (text.empty() ? "" : ", ") + key + "=" + value;
  return text.empty() ? "the base config" : text;
}

std::vector<ParameterSet> grid_sets(const std::vector<ParameterAxis>& axes) {
  if (axes.empty()) throw InputError("sweep: no --grid axis given");
  std::set<std::string> keys;
  std::size_t total = 1;
  for (const ParameterAxis& axis : axes) {
    if (!keys.insert(axis.key).second) throw InputError("--grid " + axis.key + ": the key is given twice");
    total *= axis.values.size();
    if (total > 1000000) throw InputError("--grid: more than a million parameter sets");
  }
  std::vector<ParameterSet> sets(total);
  for (std::size_t n = 0; n < total; ++n) {
    sets[n].number = n + 1;
    std::size_t rest = n;
    sets[n].values.resize(axes.size());
    for (std::size_t a = axes.size(); a-- > 0;) {  // the last axis fastest
      const std::vector<std::string>& values = axes[a].values;
      sets[n].values[a] = {axes[a].key, values[rest % values.size()]};
      rest /= values.size();
    }
  }
  return sets;
}

std::vector<ParameterSet> case_sets(const std::string& path) {
  const CsvTable table = read_csv_file(path);
  for (std::size_t c = 0; c < table.header.size(); ++c) {
    const std::string key = trimmed(table.header[c]);
    if (is_config_key(key)) continue;
    const std::string near = closest_key(key);
    throw InputError(path + ": header column " + std::to_string(c + 1) + " '" + printable(key) + "' is not a config key" +
                     (near.empty() ? " (the header row names the keys each set gives)" : " (did you mean '" + near + "'?)"));
  }
  if (table.rows.empty()) throw InputError(path + ": no parameter sets (only a header row)");
  std::vector<ParameterSet> sets;
  for (const std::vector<std::string>& row : table.rows) {
    ParameterSet set;
    set.number = sets.size() + 1;
    for (std::size_t c = 0; c < row.size(); ++c) {
      const std::string value = trimmed(row[c]);
      if (!value.empty()) set.values.emplace_back(trimmed(table.header[c]), value);
    }
    sets.push_back(std::move(set));
  }
  return sets;
}

std::string Shard::text() const { return std::to_string(index) + "/" + std::to_string(count); }

Shard slurm_array_shard(const std::function<const char*(const char*)>& environment) {
  const auto read = [&](const char* name, long long fallback) -> long long {
    const char* value = environment(name);
    if (!value) {
      if (fallback >= 0) return fallback;
      throw InputError(std::string("--shard auto: ") + name + " is not set (not a task of a Slurm job array); give --shard I/N");
    }
    const std::string text(value);
    if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos)
      throw InputError(std::string("--shard auto: ") + name + "='" + text + "' is not a whole number");
    return std::stoll(text);
  };
  const long long id = read("SLURM_ARRAY_TASK_ID", -1), count = read("SLURM_ARRAY_TASK_COUNT", -1);
  const long long min = read("SLURM_ARRAY_TASK_MIN", 1), step = read("SLURM_ARRAY_TASK_STEP", 1);
  const long long index = step > 0 && id >= min && (id - min) % step == 0 ? (id - min) / step + 1 : 0;
  if (count < 1 || index < 1 || index > count)
    throw InputError("--shard auto: task " + std::to_string(id) + " of an array of " + std::to_string(count) +
                     " from " + std::to_string(min) + " in steps of " + std::to_string(step) +
                     " is not one of its shares (an array with gaps, e.g. --array=1,4,9? give --shard I/N)");
  return {static_cast<std::size_t>(index), static_cast<std::size_t>(count)};
}

Shard parse_shard(const std::string& text) {
  if (text == "auto") return slurm_array_shard([](const char* name) { return std::getenv(name); });
  const auto bad = [&text](const std::string& why) {
    return InputError("--shard " + text + ": " + why + " (expected I/N with 1 <= I <= N, e.g. 3/10)");
  };
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) throw bad("no '/'");
  const auto whole = [&bad](const std::string& part, const char* name) {
    if (part.empty() || part.find_first_not_of("0123456789") != std::string::npos || part.size() > 9)
      throw bad(std::string(name) + " is not a whole number");
    return static_cast<std::size_t>(std::stoul(part));
  };
  Shard shard;
  shard.index = whole(text.substr(0, slash), "I");
  shard.count = whole(text.substr(slash + 1), "N");
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count) throw bad("I is out of range");
  return shard;
}

}  // namespace bitsim::core
