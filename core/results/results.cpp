// Writing a results folder so that an interrupted write never looks complete (results.hpp).
#include "core/results/results.hpp"

#include <filesystem>

#include "core/base/error.hpp"
#include "core/base/file_output.hpp"
#include "core/results/rubbing_map.hpp"

namespace bitsim::core {
namespace {

namespace fs = std::filesystem;

const char* const summary_name = "summary.json";
const char* const staging_name = ".partial";

[[noreturn]] void fail(const fs::path& path, const std::string& what, const std::string& reason) {
  throw RunError(path.string() + ": cannot " + what + (reason.empty() ? "" : ": " + reason));
}

void move_into_place(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::rename(from, to, ec);  // replaces an older file of that name in one step (POSIX rename)
  if (ec) fail(to, "move the new file into place", ec.message());
}

// An existing folder to write into: out_dir itself, created when missing.
fs::path prepare_folder(const std::string& out_dir) {
  const fs::path dir(out_dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) fail(dir, "create results folder", ec.message());
  if (!fs::is_directory(dir, ec)) fail(dir, "create results folder", "not a folder");
  return dir;
}

}  // namespace

nlohmann::ordered_json write_results(const std::string& out_dir, const Case& c, const RunResult& run,
                                     const RunTiming& timing, bool with_rubbing_map) {
  // Computed before anything is touched, so that a failure here leaves an older result whole.
  const RubbingMap map = rubbing_map(c, run);
  nlohmann::ordered_json summary_content = summary_json(c, run, timing, map);
  const std::string summary = summary_content.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";

  const fs::path dir = prepare_folder(out_dir);
  std::error_code ec;
  // From here until the new summary lands, the folder must not look complete.
  fs::remove(dir / summary_name, ec);
  if (ec) fail(dir / summary_name, "remove the older result's summary", ec.message());

  const fs::path staging = dir / staging_name;
  fs::remove_all(staging, ec);  // left by an earlier interrupted write
  if (ec) fail(staging, "remove stale staging folder", ec.message());
  fs::create_directory(staging, ec);
  if (ec) fail(staging, "create staging folder", ec.message());

  using Writer = void (*)(std::ostream&, const Case&, const RunResult&);
  const std::pair<const char*, Writer> tables[] = {
      {"steps.csv", write_steps_csv}, {"cutters.csv", write_cutters_csv}, {"contacts.csv", write_contacts_csv}};
  try {
    for (const auto& [name, writer] : tables)
      write_file((staging / name).string(), [&, writer = writer](std::ostream& out) { writer(out, c, run); });
    write_file((staging / summary_name).string(), [&](std::ostream& out) { out << summary; });
    for (const auto& [name, writer] : tables) move_into_place(staging / name, dir / name);
    for (const char* name : {rubbing_vtp_name, rubbing_ply_name}) {
      // An older result's map goes with it; a new one comes in its place.
      fs::remove(dir / name, ec);
      if (ec) fail(dir / name, "remove the older result's rubbing map", ec.message());
    }
    if (with_rubbing_map) {
      write_rubbing_files(staging.string(), c.bit(), map);
      for (const char* name : {rubbing_vtp_name, rubbing_ply_name}) move_into_place(staging / name, dir / name);
    }
    move_into_place(staging / summary_name, dir / summary_name);
  } catch (...) {
    fs::remove_all(staging, ec);
    throw;
  }
  // The result is complete; an empty staging folder that will not go is harmless, and the next
  // write clears it, so this failure is not reported.
  fs::remove(staging, ec);
  return summary_content;
}

}  // namespace bitsim::core
