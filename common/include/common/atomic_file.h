#pragma once

#include <filesystem>
#include <string_view>

namespace asl {

/// Writes `contents` to `path` atomically: a temporary file in the same folder is written,
/// flushed to disk and renamed over `path`, so a reader sees the old file or the new one,
/// never a partial one (even after a crash or SIGKILL mid-write).
/// @throws InputError naming the path when the folder does not exist or is not writable.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view contents);

/// Reads a whole file into a string.
/// @throws InputError naming the path when it cannot be opened or read.
std::string ReadFile(const std::filesystem::path& path);

}  // namespace asl
