#pragma once
/// @file flags.hpp
/// @brief Flags of a whole run (interaction.hpp, core::Flag): the per-step flags an engine
/// raises, joined where the same part is flagged for the same reason over consecutive steps, so
/// a gauge pad riding the wall for a revolution is one flag over that revolution, not 360.

#include <vector>

#include "core/run/simulation.hpp"

namespace bitsim::core {

/// The flags of the run's measured steps, merged: a flag joins the previous one of the same part
/// and reason when its window starts where that one ended. The warm-up's are left out: no result
/// reads its steps (the statistics, the loads and refine's all cover the measured ones), and
/// refining them would spend exact runs on rock that only shapes the hole. A merged flag spans the union of the windows and boxes;
/// its value is the smallest of the merged values (the thinnest chip or contact, the closest
/// miss), or the largest for "deep_contact". Ordered by first step, then as the engine listed
/// them.
std::vector<Flag> merged_flags(const RunResult& run);

}  // namespace bitsim::core
