// simulate --export-series (series_export.hpp).
#include "tools/series_export.hpp"

#include <cstdio>
#include <filesystem>

#include "core/base/error.hpp"
#include "core/base/file_output.hpp"
#include "core/mesh/mesh_io.hpp"

namespace bitsim::tools {
namespace {

namespace fs = std::filesystem;

std::string numbered(const char* what, std::size_t step) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%06zu.vtp", what, step);
  return name;
}

}  // namespace

SeriesExport::SeriesExport(const core::Case& c, std::size_t every_steps, const std::string& folder)
    : case_(c), every_(every_steps), folder_((fs::path(folder) / "series").string()), next_(every_steps - 1) {
  std::error_code ec;
  fs::create_directories(folder_, ec);
  if (ec) throw core::RunError(folder_ + ": cannot create: " + ec.message());
  // An older series.pvd would index this run's files with another's.
  fs::remove(fs::path(folder_) / "series.pvd", ec);
}

void SeriesExport::at_step_end(const core::StepResult& step, const core::Engine& engine) {
  if (step.index < next_) return;
  next_ = (step.index / every_ + 1) * every_ + every_ - 1;
  const core::Bit& bit = case_.bit();
  Frame frame{step.t1_s, numbered("hole", step.index), numbered("bit", step.index), ""};
  core::write_vtp_file((fs::path(folder_) / frame.hole).string(), {{"hole", engine.rock_surface()}});
  std::vector<core::NamedMesh> placed, touching;
  for (std::size_t p = 0; p < bit.parts.size(); ++p) {
    core::NamedMesh part{bit.parts[p].name, core::transformed(bit.parts[p].mesh, step.pose)};
    if (!core::removes_rock(bit.parts[p].role) && step.interactions.parts[p].contact.area_mm2 > 0) touching.push_back(part);
    placed.push_back(std::move(part));
  }
  core::write_vtp_file((fs::path(folder_) / frame.bit).string(), placed);
  if (!touching.empty()) {
    frame.contacts = numbered("contacts", step.index);
    core::write_vtp_file((fs::path(folder_) / frame.contacts).string(), touching);
  }
  frames_.push_back(frame);
}

std::string SeriesExport::finish() const {
  const std::string index = (fs::path(folder_) / "series.pvd").string();
  core::write_file_atomically(index, [this](std::ostream& out) {
    out.precision(15);
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
    for (const Frame& f : frames_) {
      out << "<DataSet timestep=\"" << f.t_s << "\" part=\"0\" name=\"hole\" file=\"" << f.hole << "\"/>\n";
      out << "<DataSet timestep=\"" << f.t_s << "\" part=\"1\" name=\"bit\" file=\"" << f.bit << "\"/>\n";
      if (!f.contacts.empty())
        out << "<DataSet timestep=\"" << f.t_s << "\" part=\"2\" name=\"contacts\" file=\"" << f.contacts << "\"/>\n";
    }
    out << "</Collection>\n</VTKFile>\n";
  });
  return "wrote " + index + " (" + std::to_string(frames_.size()) + " steps of hole, bit and contacts)";
}

}  // namespace bitsim::tools
