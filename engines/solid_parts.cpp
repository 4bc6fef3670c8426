#include "engines/solid_parts.hpp"

#include "brep/solid_check.hpp"
#include "core/base/error.hpp"

namespace bitsim::engines {

void require_solid_parts(const core::Bit& bit, const core::BitSource& source) {
  if (source.file.empty()) return;
  for (const core::Part& part : bit.parts)
    if (const std::string defect = brep::solid_defect(
            part.mesh, part.role == core::PartRole::cutter ? brep::Shells::overlap : brep::Shells::apart);
        !defect.empty())
      throw core::InputError(source.file + ": part '" + part.name + "': " + defect);
}

core::Case checked_case(core::Config config) {
  core::Case c(std::move(config));
  require_solid_parts(c.bit(), c.config().bit);
  return c;
}

}  // namespace bitsim::engines
