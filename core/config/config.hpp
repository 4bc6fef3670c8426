#pragma once
/// @file config.hpp
/// @brief Run configuration: JSON files with the sections bit, motion, rock, models, run, voxel
/// and brep, `--set KEY=VALUE` overrides, validation against the schema (config_schema.hpp), and
/// the typed options the rest of the program takes, filled from the one key table
/// (config_keys.cpp). Every range is checked here, where input enters; what is built from a
/// Config does not check it again.
///
/// Resolution order: schema defaults, then the file, then the overrides in order. Unknown keys
/// are errors with the closest valid key suggested, so a typo never silently runs a default.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/bit/bit_source.hpp"
#include "core/config/engine_options.hpp"
#include "core/motion/motion_options.hpp"
#include "core/physics/rock.hpp"
#include "core/motion/schedule.hpp"

namespace bitsim::core {

struct Config {
  std::string source;          ///< the config file, or "<default case>"
  std::string base_dir = ".";  ///< the folder its relative file paths (bit.file, ...) are taken from
  nlohmann::json resolved;     ///< every key in config units: what results echo back
  BitSource bit;
  MotionOptions motion;        ///< table samples are loaded for a `table` motion
  RockOptions rock;            ///< at least one layer
  RockModels models;           ///< models.*: what layers that do not set their own inherit
  RunOptions run;
  VoxelOptions voxel;
  BrepOptions brep;
};

/// Reads `path` ("" = the embedded default case, i.e. an empty config) and resolves it.
/// @throw InputError naming the file and, where it applies, line, key and value at fault.
Config load_config(const std::string& path, const std::vector<std::string>& overrides = {});

/// Resolves an already-parsed config. `source` names it in messages; relative file paths in it
/// are taken relative to `base_dir`.
Config resolve_config(const nlohmann::json& user, const std::string& source,
                      const std::vector<std::string>& overrides = {}, const std::string& base_dir = ".");

/// Applies one "dotted.key=value" override to `config` (a user config, before resolution).
/// The value is read as JSON when it parses as JSON (numbers, true/false, arrays, quoted
/// strings) and as a plain string otherwise ("0.2mm", "gerbaud").
/// @throw InputError for a malformed override or a path through a non-object.
void apply_override(nlohmann::json& config, const std::string& assignment);

/// The valid key closest to `key` (edit distance), or "" when none is close.
std::string closest_key(const std::string& key);

/// Whether `key` (dotted, list entries by index: "rock.layers.1.top") names a config key or a
/// section of them.
bool is_config_key(const std::string& key);

}  // namespace bitsim::core
