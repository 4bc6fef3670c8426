// Running the sets of a sweep, `jobs` at a time, and its sweep.csv (sweep.hpp).
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <thread>

#include <tbb/info.h>

#include <nlohmann/json.hpp>
#include <tbb/task_arena.h>

#include "core/config/config.hpp"
#include "core/base/csv.hpp"
#include "core/base/error.hpp"
#include "core/base/file_output.hpp"
#include "core/base/wall_clock.hpp"
#include "tools/case_run.hpp"
#include "tools/progress.hpp"
#include "tools/sweep.hpp"
#include "tools/sweep_files.hpp"

namespace bitsim::tools {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

// What is swept: the sets of the whole sweep and their parameter columns.
struct SweepPlan {
  std::vector<std::string> keys;
  std::vector<core::ParameterSet> sets;
  OrderedJson definition;  ///< sweep.json's "sweep"
};

SweepPlan plan_sweep(const SweepArguments& arguments) {
  SweepPlan plan;
  OrderedJson& definition = plan.definition;
  const CaseArguments& base = arguments.case_arguments;
  // An inline config is itself what was swept: another dict is another sweep.
  if (!base.inline_config.is_null())
    definition["config"] = base.inline_config;
  else
    definition["config"] = base.config.empty() ? "<default case>" : base.config;
  definition["overrides"] = arguments.case_arguments.overrides;
  if (!arguments.cases.empty()) {
    plan.sets = core::case_sets(arguments.cases);
    OrderedJson rows = OrderedJson::array();
    for (const core::ParameterSet& set : plan.sets) {
      OrderedJson row = OrderedJson::object();
      for (const auto& [key, value] : set.values) {
        row[key] = value;
        if (std::find(plan.keys.begin(), plan.keys.end(), key) == plan.keys.end()) plan.keys.push_back(key);
      }
      rows.push_back(row);
    }
    // The rows themselves, not only the file's name: an edited cases file is another sweep.
    definition["cases"] = {{"file", arguments.cases}, {"rows", rows}};
  } else {
    std::vector<core::ParameterAxis> axes;
    OrderedJson grid = OrderedJson::array();
    for (const std::string& argument : arguments.grid) {
      axes.push_back(core::parse_grid_axis(argument));
      plan.keys.push_back(axes.back().key);
      grid.push_back({{"key", axes.back().key}, {"values", axes.back().values}});
    }
    plan.sets = core::grid_sets(axes);
    definition["grid"] = grid;
  }
  definition["sets"] = plan.sets.size();
  return plan;
}

std::string default_folder(const SweepArguments& arguments, const core::Shard& shard, bool sharded) {
  std::string suffix = "-sweep";
  if (sharded) suffix += "-shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count);
  return default_results_folder(arguments.case_arguments.config, suffix);
}

enum class SetStatus { complete_before, ok, failed, not_run };

struct SetTask {
  const core::ParameterSet* set = nullptr;
  core::Config config;
  std::string folder;          ///< relative to the sweep folder: sets/NNN
  SetStatus status = SetStatus::not_run;
  std::string error;
  Json summary;                ///< of a complete set
};

// The summary of a complete earlier run of the same config, or null.
Json earlier_summary(const fs::path& folder, const core::Config& config) {
  std::ifstream in(folder / "summary.json");
  if (!in) return nullptr;
  Json summary = Json::parse(in, nullptr, false);
  if (summary.is_discarded() || !summary.is_object() || !summary.contains("engine") || summary["engine"] != "voxel" ||
      !summary.contains("config") || summary["config"] != config.resolved)
    return nullptr;
  return summary;
}

// The progress of all running sets on one bar, and Ctrl-C for all of them. Sets report from
// their own threads; the bar is drawn under a lock.
class SweepProgress {
public:
  SweepProgress(core::ProgressHook& bar, std::size_t total, std::size_t done, std::size_t slots)
      : bar_(bar), total_(total), done_(static_cast<double>(done)), running_(slots, 0.0) {}

  class SetHook final : public core::ProgressHook {
  public:
    SetHook(SweepProgress& owner, std::size_t slot) : owner_(owner), slot_(slot) {}
    void on_step(std::size_t done, std::size_t total) override {
      owner_.update(slot_, total > 0 ? static_cast<double>(done) / static_cast<double>(total) : 1.0);
    }
    bool cancelled() const override { return owner_.cancelled(); }

  private:
    SweepProgress& owner_;
    std::size_t slot_;
  };

  void update(std::size_t slot, double fraction) {
    const std::lock_guard<std::mutex> lock(mutex_);
    running_[slot] = fraction;
    draw();
  }
  void set_done(std::size_t slot) {
    const std::lock_guard<std::mutex> lock(mutex_);
    running_[slot] = 0;
    done_ += 1;
    draw();
  }
  bool cancelled() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return bar_.cancelled();
  }

private:
  void draw() {
    double done = done_;
    for (const double fraction : running_) done += fraction;
    bar_.on_progress(done, total_);
  }

  core::ProgressHook& bar_;
  std::size_t total_;
  double done_;
  std::vector<double> running_;
  mutable std::mutex mutex_;
};

// Runs one set in `arena`, its share of the cores: sets side by side each on their own threads
// run faster than sets sharing all threads (bench/README.md, "Choices measured").
void run_set(SetTask& task, const fs::path& sweep_folder, SweepProgress& progress, std::size_t slot,
             tbb::task_arena& arena) {
  arena.execute([&] {
    try {
      CaseRun run(task.config, engines::EngineKind::voxel);
      SweepProgress::SetHook hook(progress, slot);
      run.run(&hook);
      // A set's folder without the rubbing map: a whole bit's, a few megabytes, for every set.
      task.summary = Json(run.write_results((sweep_folder / task.folder).string(), false));
      task.status = SetStatus::ok;
    } catch (const std::exception& e) {
      task.status = progress.cancelled() ? SetStatus::not_run : SetStatus::failed;
      task.error = e.what();
    }
  });
  progress.set_done(slot);
}

// The cores this process may run on: its affinity mask, as a Slurm job's or taskset's (what TBB
// reads), not the machine's.
std::size_t available_cores() { return static_cast<std::size_t>(std::max(1, tbb::info::default_concurrency())); }

// Runs the tasks not complete before, `jobs` at a time; stops taking new ones on Ctrl-C.
void run_sets(std::vector<SetTask>& tasks, const fs::path& folder, std::size_t jobs, core::ProgressHook& bar) {
  std::vector<SetTask*> pending;
  for (SetTask& task : tasks)
    if (task.status != SetStatus::complete_before) pending.push_back(&task);
  if (pending.empty()) return;
  jobs = std::clamp<std::size_t>(jobs, 1, pending.size());
  SweepProgress progress(bar, tasks.size(), tasks.size() - pending.size(), jobs);
  std::atomic<std::size_t> next{0};
  const int threads = std::max(1, static_cast<int>(available_cores() / jobs));
  const auto work = [&](std::size_t slot) {
    tbb::task_arena arena(threads);
    for (std::size_t i = next++; i < pending.size(); i = next++) {
      if (progress.cancelled()) return;  // the rest stay not_run
      run_set(*pending[i], folder, progress, slot, arena);
    }
  };
  std::vector<std::thread> workers;
  for (std::size_t slot = 1; slot < jobs; ++slot) workers.emplace_back(work, slot);
  work(0);
  for (std::thread& worker : workers) worker.join();
}

const char* status_text(SetStatus status) {
  switch (status) {
    case SetStatus::complete_before:
    case SetStatus::ok: return "ok";
    case SetStatus::failed: return "failed";
    case SetStatus::not_run: return "not run";
  }
  return "";
}

void write_table(const fs::path& path, const std::vector<std::string>& keys, const std::vector<SetTask>& tasks) {
  core::write_file_atomically(path.string(), [&](std::ostream& out) {
    std::vector<std::string> columns{"set"};
    columns.insert(columns.end(), keys.begin(), keys.end());
    columns.insert(columns.end(), sweep_result_columns.begin(), sweep_result_columns.end());
    core::CsvWriter csv(out, columns);
    for (const SetTask& task : tasks) {
      csv.count(static_cast<long long>(task.set->number));
      for (const std::string& key : keys) {
        const auto it = std::find_if(task.set->values.begin(), task.set->values.end(),
                                     [&key](const auto& value) { return value.first == key; });
        csv.text(it == task.set->values.end() ? "" : it->second);
      }
      csv.text(status_text(task.status));
      write_summary_fields(csv, task.summary);
      csv.text(task.folder).text(task.error);
      csv.end_row();
    }
  });
}

}  // namespace

void run_sweep(const SweepArguments& arguments, core::ProgressHook* progress) {
  const core::WallClock::time_point started = core::WallClock::now();
  // First, so Ctrl-C is a request to stop from here on.
  std::optional<TerminalProgress> bar;
  if (progress == nullptr) progress = &bar.emplace(ProgressOptions::of("sweep", arguments.quiet, "sets"));

  const SweepPlan plan = plan_sweep(arguments);
  const bool sharded = !arguments.shard.empty();
  const core::Shard shard = sharded ? core::parse_shard(arguments.shard) : core::Shard{};
  const fs::path folder = arguments.out.empty() ? default_folder(arguments, shard, sharded) : arguments.out;

  // Every set's case is checked before any runs.
  std::vector<SetTask> tasks;
  const int width = std::max(3, static_cast<int>(std::to_string(plan.sets.size()).size()));
  for (const core::ParameterSet& set : plan.sets) {
    if (!shard.holds(set)) continue;
    SetTask task;
    task.set = &set;
    try {
      task.config = arguments.case_arguments.load(set.overrides());
      check_case(task.config);
    } catch (const core::InputError& e) {
      throw core::InputError("set " + std::to_string(set.number) + " (" + set.description() + "): " + e.what());
    }
    char name[32];
    std::snprintf(name, sizeof name, "%0*zu", width, set.number);
    task.folder = (fs::path("sets") / name).string();
    tasks.push_back(std::move(task));
  }
  if (tasks.empty())
    throw core::InputError("--shard " + shard.text() + ": holds none of the sweep's " +
                           std::to_string(plan.sets.size()) + " sets");

  claim_sweep_folder(folder, plan.definition, shard);
  for (SetTask& task : tasks) {
    task.summary = earlier_summary(folder / task.folder, task.config);
    if (!task.summary.is_null()) task.status = SetStatus::complete_before;
  }
  const std::size_t complete_before = static_cast<std::size_t>(
      std::count_if(tasks.begin(), tasks.end(), [](const SetTask& t) { return t.status == SetStatus::complete_before; }));
  const std::size_t jobs =
      arguments.jobs > 0 ? static_cast<std::size_t>(arguments.jobs) : available_cores();
  run_sets(tasks, folder, jobs, *progress);
  if (bar) bar->finish();
  write_table(folder / sweep_table_name, plan.keys, tasks);

  std::vector<std::string> failed;
  std::size_t not_run = 0;
  for (const SetTask& task : tasks) {
    if (task.status == SetStatus::failed)
      failed.push_back("set " + std::to_string(task.set->number) + " (" + task.set->description() + "): " + task.error);
    not_run += task.status == SetStatus::not_run;
  }
  const std::size_t ran = tasks.size() - complete_before - failed.size() - not_run;
  if (!arguments.quiet) {
    std::cout << folder.string() << ": " << tasks.size() << " sets" << (sharded ? " (share " + shard.text() + ")" : "")
              << ", " << ran << " run, " << complete_before << " complete before, " << failed.size() << " failed, "
              << not_run << " not run; " << clock_text(core::seconds_since(started)) << " wall, " << std::min(jobs, tasks.size())
              << (std::min(jobs, tasks.size()) == 1 ? " set" : " sets") << " at a time on " << available_cores()
              << (available_cores() == 1 ? " core" : " cores") << "\n"
              << "  " << (folder / sweep_table_name).string() << ": one row per set\n";
  }
  if (not_run > 0)
    throw core::Cancelled("sweep: cancelled; " + std::to_string(not_run) + " sets not run (rerun the same command to " +
                         "run them; complete sets are kept)");
  if (!failed.empty()) {
    std::string message = "sweep: " + std::to_string(failed.size()) + " of " + std::to_string(tasks.size()) +
                          " sets failed (rerun the same command to retry them): " + failed.front();
    if (failed.size() > 1) message += "; and " + std::to_string(failed.size() - 1) + " more (see sweep.csv)";
    throw core::RunError(message);
  }
}

}  // namespace bitsim::tools
