#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/world_spec.h"

/// @file
/// World files: JSON, versioned ("version": 1), documented in docs/world-format.md.
/// Every field is validated with a message naming the file, the JSON path and the fix
/// (`simple.json: obstacles[3].shape.size[0]: must be > 0 (got -1)`); unknown keys are errors.
/// Load -> save -> load gives an equal WorldSpec.

namespace asl::sim {

/// Reads and validates a world file. @throws InputError on any problem.
WorldSpec LoadWorld(const std::filesystem::path& path);

/// Parses and validates world JSON text; `source` names it in messages.
/// @throws InputError on any problem.
WorldSpec ParseWorld(const std::string& text, const std::string& source,
                     const std::filesystem::path& source_dir = {});

/// Checks a spec built in code with the same rules as a file (`source` prefixes messages).
/// @throws InputError on the first problem.
void ValidateWorld(const WorldSpec& spec, const std::string& source = "world");

/// The JSON of a spec (what SaveWorld writes).
nlohmann::json WorldToJson(const WorldSpec& spec);

/// Writes a world file atomically (validated first). @throws InputError.
void SaveWorld(const WorldSpec& spec, const std::filesystem::path& path);

}  // namespace asl::sim
