#pragma once
/// @file solid_parts.hpp
/// @brief A case whose bit file's parts are solids: each shell free of crossings, a contact
/// part's shells apart from one another, a cutter's free to overlap (brep/solid_check.hpp). Core's reader checks what edges show (closed, outward);
/// this needs exact predicates, which live with CGAL. Generated parts are solids by
/// construction (tests/brep/test_solid_check.cpp holds the default bit to it).

#include "core/bit/bit.hpp"
#include "core/bit/bit_source.hpp"
#include "core/run/case.hpp"

namespace bitsim::engines {

/// @throw InputError "<bit file>: part '<name>': <defect>" for the first part of a bit read
///        from `source.file` that is no solid; nothing for a generated bit.
void require_solid_parts(const core::Bit& bit, const core::BitSource& source);

/// core::Case(config), its bit checked by require_solid_parts. Every command makes its cases here.
core::Case checked_case(core::Config config);

}  // namespace bitsim::engines
