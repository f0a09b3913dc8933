#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include <unistd.h>

#include "common/error.h"

/// @file
/// One function per reader of outside data: feed it arbitrary bytes; it must return normally
/// or throw asl::InputError. Anything else (another exception, a sanitizer report, a signal)
/// is a bug. Shared by the libFuzzer targets in fuzz/ and the corpus replay test in
/// tests/fuzz/, so CI replays the corpus through exactly the code the fuzzers ran.
///
/// The readers that take a path (URDF, PGM+YAML, checkpoint) get the bytes through a
/// per-process scratch folder under the system temp directory.

namespace asl::fuzz {

/// The per-process scratch folder (created on first use).
inline const std::filesystem::path& ScratchDir() {
  static const std::filesystem::path dir = [] {
    std::filesystem::path d = std::filesystem::temp_directory_path() /
                              ("asl-fuzz-" + std::to_string(static_cast<long long>(getpid())));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

/// Writes `bytes` to `path` (plain, not atomic: scratch data).
inline void WriteScratch(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

/// Splits `bytes` at the first occurrence of `separator`: the part before and the part after
/// (all of `bytes` and an empty string when there is none).
inline std::pair<std::string_view, std::string_view> SplitAt(std::string_view bytes,
                                                             std::string_view separator) {
  const size_t at = bytes.find(separator);
  if (at == std::string_view::npos) return {bytes, {}};
  return {bytes.substr(0, at), bytes.substr(at + separator.size())};
}

/// Runs `reader` and swallows asl::InputError, the one documented failure of a reader.
template <typename Reader>
void ExpectOnlyInputError(Reader&& reader) {
  try {
    reader();
  } catch (const asl::InputError&) {
  }
}

/// World JSON through sim::ParseWorld (mesh paths relative to the scratch folder).
void FuzzWorld(const uint8_t* data, size_t size);

/// URDF through sim::LoadRobotModel (written to a file in the scratch folder; meshes it names
/// are looked up beside it, so a fuzzed mesh path must not exist or be a harmless file).
void FuzzUrdf(const uint8_t* data, size_t size);

/// CARMEN log text through mapping::ParseCarmenLog.
void FuzzCarmen(const uint8_t* data, size_t size);

/// A map_server pair through mapping::ReadPgmYaml: the bytes before the first line
/// "---PGM---" are the YAML, the rest is written as the PGM file "map.pgm" beside it.
void FuzzPgmYaml(const uint8_t* data, size_t size);

/// A checkpoint file through rl::LoadCheckpoint.
void FuzzCheckpoint(const uint8_t* data, size_t size);

}  // namespace asl::fuzz
