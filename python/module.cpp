// `import bitsim`: the simulator from Python (docs/python.md). Every function takes a config as
// the command line does (a file, a dict, or None for the built-in default case) and runs
// through the same code as `bitsim simulate`, `bitsim bit` and `bitsim sweep`, so a Result
// holds what that command's results folder would.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "core/base/csv.hpp"
#include "core/base/error.hpp"
#include "core/bit/bit_source.hpp"
#include "core/config/config_schema.hpp"
#include "core/results/results.hpp"
#include "engines/solid_parts.hpp"
#include "python/columns.hpp"
#include "python/python_progress.hpp"
#include "tools/case_run.hpp"
#include "tools/commands.hpp"
#include "tools/cutter_table.hpp"
#include "tools/sweep.hpp"
#include "tools/sweep_files.hpp"

namespace bitsim::python {
namespace {

namespace py = pybind11;
namespace fs = std::filesystem;

// A run's results as its results folder holds them (docs/results.md): summary.json as a dict,
// steps.csv, cutters.csv and contacts.csv as dicts of columns.
struct Result {
  py::dict summary;
  py::dict steps;
  py::dict cutters;
  py::dict contacts;
};

// The text `write` puts into a stream.
template <typename Write>
std::string written(Write write) {
  std::ostringstream out;
  write(out);
  return out.str();
}

// A path argument (str or os.PathLike) as text.
std::string path_text(const py::handle& path) {
  return py::str(py::module_::import("os").attr("fspath")(path)).cast<std::string>();
}

std::string file_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::InputError(path.string() + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The config argument of every function: None (the built-in default case), a file path, or a
// dict in the config file's form, with "KEY=VALUE" overrides after it.
tools::CaseArguments case_arguments(const py::object& config, const std::vector<std::string>& overrides) {
  tools::CaseArguments arguments;
  arguments.overrides = overrides;
  if (config.is_none()) return arguments;
  if (py::isinstance<py::dict>(config)) {
    arguments.config = "<config dict>";
    arguments.inline_config = json_value(config, arguments.config);
    return arguments;
  }
  if (py::isinstance<py::str>(config) || py::hasattr(config, "__fspath__")) {
    arguments.config = path_text(config);
    return arguments;
  }
  throw core::InputError("config: expected None, a file path or a dict, got " +
                         std::string(py::str(config.get_type().attr("__name__"))));
}

Result run_result(const tools::CaseRun& run, const nlohmann::ordered_json& summary) {
  const core::Case& c = run.run_case();
  const core::RunResult& r = run.result();
  Result result;
  result.summary = python_value(summary);
  result.steps = csv_columns(written([&](std::ostream& out) { core::write_steps_csv(out, c, r); }), "steps");
  result.cutters = csv_columns(written([&](std::ostream& out) { core::write_cutters_csv(out, c, r); }), "cutters");
  result.contacts = csv_columns(written([&](std::ostream& out) { core::write_contacts_csv(out, c, r); }), "contacts");
  return result;
}

Result simulate(const py::object& config, const std::string& engine, const std::vector<std::string>& overrides,
                const py::object& out, const py::object& progress) {
  const core::WallClock::time_point started = core::WallClock::now();
  const auto kind = engines::engine_kind(engine);
  if (!kind) {
    std::string names;
    for (const std::string& name : engines::engine_names()) names += (names.empty() ? "" : " or ") + name;
    throw core::InputError("engine '" + engine + "': choose " + names);
  }
  const tools::CaseArguments arguments = case_arguments(config, overrides);
  std::string folder;
  if (!out.is_none()) {
    folder = path_text(out);
    tools::check_results_folder(folder);
  }
  PythonProgress hook(progress);
  std::optional<tools::CaseRun> run;
  nlohmann::ordered_json summary;
  try {
    py::gil_scoped_release released;
    run.emplace(arguments.load(), *kind, started);
    run->run(&hook);
    summary = folder.empty() ? run->summary() : run->write_results(folder);
  } catch (...) {
    hook.rethrow();  // the callback's own exception, when it was what stopped the run
    throw;
  }
  hook.rethrow();  // raised at the last step, after which nothing polls
  return run_result(*run, summary);
}

Result load(const py::object& folder_argument) {
  const fs::path folder = path_text(folder_argument);
  if (!fs::exists(folder / "summary.json"))
    throw core::InputError(folder.string() + ": not a complete results folder (no summary.json)");
  Result result;
  const std::string summary_path = (folder / "summary.json").string();
  try {
    result.summary = py::module_::import("json").attr("loads")(file_text(summary_path));
  } catch (py::error_already_set& e) {
    throw core::InputError(summary_path + ": " + std::string(py::str(e.value())));
  }
  result.steps = table_columns(core::read_csv_file((folder / "steps.csv").string()));
  result.cutters = table_columns(core::read_csv_file((folder / "cutters.csv").string()));
  result.contacts = table_columns(core::read_csv_file((folder / "contacts.csv").string()));
  return result;
}

// The cutter table of `bitsim bit`, one column per field of its printed table.
py::dict bit(const py::object& config, const std::vector<std::string>& overrides) {
  const core::Config resolved = case_arguments(config, overrides).load();
  const core::Bit b = core::load_bit(resolved.bit);
  engines::require_solid_parts(b, resolved.bit);
  const std::string table = written([&](std::ostream& out) {
    core::CsvWriter csv(out, {"id", "blade", "row", "radius_mm", "height_mm", "profile_angle_deg", "back_rake_deg",
                              "side_rake_deg", "diameter_mm", "exposure_mm", "reach_min_mm", "reach_max_mm", "table"});
    for (const tools::CutterRow& c : tools::cutter_table(b)) {
      csv.count(c.id).count(c.blade).count(c.row).number(c.radius_mm).number(c.height_mm).number(c.profile_angle_deg);
      csv.number(c.back_rake_deg).number(c.side_rake_deg).number(c.diameter_mm);
      if (std::isnan(c.exposure_mm))
        csv.text("");
      else
        csv.number(c.exposure_mm);
      csv.number(c.reach_min_mm).number(c.reach_max_mm).text(c.table);
      csv.end_row();
    }
  });
  py::dict result;
  result["name"] = b.name;
  result["diameter_mm"] = b.diameter_mm;
  result["blades"] = b.blade_count;
  result["reach_radius_mm"] = b.reach_radius_mm();
  result["cutters"] = csv_columns(table, "cutters");
  return result;
}

// A grid axis's values as `--grid` takes them: "a,b,c" or "start:stop:count" as written, or a
// list whose entries are each one value.
std::string grid_text(const std::string& key, const py::handle& values) {
  if (py::isinstance<py::str>(values)) return key + "=" + values.cast<std::string>();
  if (!py::isinstance<py::sequence>(values))
    throw core::InputError("grid '" + key + "': expected a list of values or a \"a,b,c\" or \"start:stop:count\" text");
  std::string text = key + "=";
  bool first = true;
  for (const py::handle value : values) {
    text += first ? "" : ",";
    first = false;
    if (py::isinstance<py::str>(value)) {
      text += value.cast<std::string>();
    } else {
      // A NumPy number (np.arange's) as the Python number it holds, which JSON takes.
      const py::object plain = py::hasattr(value, "item") ? value.attr("item")() : py::reinterpret_borrow<py::object>(value);
      text += json_value(plain, "grid '" + key + "'").dump();
    }
  }
  return text;
}

struct Sweep {
  std::string folder;  ///< absolute
  py::dict table;      ///< sweep.csv's columns
  struct Set {
    std::string status, folder, error;
  };
  std::map<std::size_t, Set> sets;  ///< by number

  Result result(std::size_t number) const {
    const auto it = sets.find(number);
    if (it == sets.end()) throw core::InputError(folder + ": no set " + std::to_string(number) + " in " + tools::sweep_table_name);
    const Set& set = it->second;
    if (set.status != "ok")
      throw core::InputError(folder + ": set " + std::to_string(number) + " is " + set.status +
                             (set.error.empty() ? "" : ": " + set.error));
    return load(py::str((fs::path(folder) / set.folder).string()));
  }
};

Sweep sweep(const py::object& config, const py::object& grid, const py::object& cases, const py::object& out,
            const std::vector<std::string>& overrides, const std::string& shard, int jobs, const py::object& progress) {
  tools::SweepArguments arguments;
  arguments.case_arguments = case_arguments(config, overrides);
  if (grid.is_none() == cases.is_none()) throw core::InputError("sweep: give either grid or cases");
  if (!grid.is_none()) {
    if (!py::isinstance<py::dict>(grid)) throw core::InputError("grid: expected a dict {key: values}");
    for (const auto& [key, values] : grid.cast<py::dict>()) arguments.grid.push_back(grid_text(py::str(key), values));
  } else {
    arguments.cases = path_text(cases);
  }
  arguments.out = path_text(out);
  arguments.shard = shard;
  if (jobs < 0) throw core::InputError("jobs: must be 0 (one set per core) or more (got " + std::to_string(jobs) + ")");
  arguments.jobs = jobs;
  arguments.quiet = true;
  PythonProgress hook(progress);
  try {
    py::gil_scoped_release released;
    tools::run_sweep(arguments, &hook);
  } catch (...) {
    hook.rethrow();
    throw;
  }
  hook.rethrow();
  Sweep result;
  result.folder = fs::absolute(arguments.out).lexically_normal().string();
  const core::CsvTable table = core::read_csv_file((fs::path(arguments.out) / tools::sweep_table_name).string());
  result.table = table_columns(table);
  const int number = table.column("set"), status = table.column("status"), folder = table.column("folder"),
            error = table.column("error");
  for (const auto& row : table.rows)
    result.sets[std::stoul(row[static_cast<std::size_t>(number)])] = {
        row[static_cast<std::size_t>(status)], row[static_cast<std::size_t>(folder)], row[static_cast<std::size_t>(error)]};
  return result;
}

const char* const config_doc =
    "config: None (the built-in default case), a config file's path, or a dict in the config file's form "
    "(sections bit, motion, rock, models, run, voxel, brep; see `bitsim config --reference`); "
    "overrides: \"KEY=VALUE\" texts applied after it, as --set.";

}  // namespace
}  // namespace bitsim::python

PYBIND11_MODULE(bitsim, m) {
  namespace py = pybind11;
  using namespace bitsim::python;
  namespace core = bitsim::core;
  m.doc() = "bitsim: 3D PDC drill-bit simulator. simulate() runs one case, sweep() many, bit() builds a bit's "
            "cutter table, load() reads a results folder. Errors are bitsim.InputError (bad input, a ValueError) "
            "and bitsim.RunError (a run that failed); Ctrl-C stops a run with KeyboardInterrupt.";
  m.attr("__version__") = BITSIM_VERSION;

  py::register_exception<core::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<core::RunError>(m, "RunError", PyExc_RuntimeError);
  // Registered last, so tried first: Cancelled is a kind of RunError.
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const core::Cancelled& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    }
  });

  py::class_<Result>(m, "Result", "A run's results, as its results folder holds them (docs/results.md).")
      .def_readonly("summary", &Result::summary, "summary.json as a dict")
      .def_readonly("steps", &Result::steps, "steps.csv: {column: NumPy array}, one entry per step")
      .def_readonly("cutters", &Result::cutters, "cutters.csv: {column: NumPy array}, one entry per cutter per step")
      .def_readonly("contacts", &Result::contacts,
                    "contacts.csv: {column: NumPy array or list of str}, one entry per contact part per step in contact")
      .def("__repr__", [](const Result& r) {
        return "<bitsim.Result: " + std::string(py::str(r.summary["engine"])) + " engine, " +
               std::string(py::str(r.summary["steps"])) + " steps, " +
               std::to_string(py::len(r.summary["cutters"])) + " cutters>";
      });

  py::class_<Sweep>(m, "Sweep", "A sweep folder (`bitsim sweep`): its sweep.csv and its sets' results.")
      .def_readonly("folder", &Sweep::folder)
      .def_readonly("table", &Sweep::table, "sweep.csv: {column: NumPy array or list of str}, one entry per set")
      .def("result", &Sweep::result, py::arg("set"), "The results of set number `set` (sweep.csv's `set`).")
      .def("__len__", [](const Sweep& s) { return py::len(s.table["set"]); })
      .def("__repr__", [](const Sweep& s) {
        return "<bitsim.Sweep: " + s.folder + ", " + std::to_string(py::len(s.table["set"])) + " sets>";
      });

  m.def("simulate", &simulate, py::arg("config") = py::none(), py::kw_only(), py::arg("engine") = "voxel",
        py::arg("overrides") = std::vector<std::string>{}, py::arg("out") = py::none(), py::arg("progress") = py::none(),
        (std::string("Runs one case, as `bitsim simulate`, and returns its Result. ") + config_doc +
         " engine: \"voxel\" (fast) or \"brep\" (exact). out: also write the results folder there. "
         "progress(done, total): told the steps done.")
            .c_str());
  m.def("sweep", &sweep, py::arg("config") = py::none(), py::kw_only(), py::arg("grid") = py::none(),
        py::arg("cases") = py::none(), py::arg("out"), py::arg("overrides") = std::vector<std::string>{},
        py::arg("shard") = "", py::arg("jobs") = 0, py::arg("progress") = py::none(),
        (std::string("Runs many parameter sets on the voxel engine into the sweep folder `out`, as `bitsim sweep`, "
                     "and returns the Sweep. ") +
         config_doc +
         " grid: {key: [values]} (or {key: \"start:stop:count\"}), the product of its axes; cases: a cases CSV "
         "instead. shard: \"I/N\". jobs: sets at once (0: one per core). progress(done, total): told the sets "
         "done, fractions while they run, possibly from the sweep's threads. A rerun into the same folder runs "
         "only the sets not complete.")
            .c_str());
  m.def("bit", &bit, py::arg("config") = py::none(), py::kw_only(), py::arg("overrides") = std::vector<std::string>{},
        (std::string("Builds the configured bit, as `bitsim bit`: {name, diameter_mm, blades, reach_radius_mm, "
                     "cutters: {column: NumPy array}}. ") +
         config_doc)
            .c_str());
  m.def("load", &load, py::arg("folder"), "Reads a results folder (`bitsim simulate --out`) into a Result.");
  m.def("config", [](const py::object& config, const std::vector<std::string>& overrides) {
        return python_value(nlohmann::ordered_json(case_arguments(config, overrides).load().resolved));
      }, py::arg("config") = py::none(), py::kw_only(), py::arg("overrides") = std::vector<std::string>{},
        (std::string("The resolved config, every key, as `bitsim config`. ") + config_doc).c_str());
  m.def("json_schema", []() { return python_value(core::config_json_schema()); },
        "The config's JSON Schema, as `bitsim config --json-schema`.");
}
