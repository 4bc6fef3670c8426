#include "core/results/flags.hpp"

#include <algorithm>
#include <map>
#include <utility>

namespace bitsim::core {

std::vector<Flag> merged_flags(const RunResult& run) {
  std::vector<Flag> merged;
  // The open flag (index into `merged`) of each part and reason.
  std::map<std::pair<int, std::string>, std::size_t> open;
  for (const StepResult& step : run.steps) {
    if (!step.measured) continue;
    for (const Flag& flag : step.interactions.flags) {
      const auto key = std::make_pair(flag.part, flag.reason);
      const auto it = open.find(key);
      if (it != open.end() && merged[it->second].t1_s == flag.t0_s) {
        Flag& m = merged[it->second];
        m.t1_s = flag.t1_s;
        m.box.extend(flag.box);
        m.value = flag.reason == "deep_contact" ? std::max(m.value, flag.value) : std::min(m.value, flag.value);
        continue;
      }
      open[key] = merged.size();
      merged.push_back(flag);
    }
  }
  return merged;
}

}  // namespace bitsim::core
