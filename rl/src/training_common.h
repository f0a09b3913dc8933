#pragma once

// Private: small pieces of a training run that do not depend on the algorithm (RNG state as
// text, per-env seeds, CSV truncation and stale temporaries on resume). Used by both trainers.

#include <cstdint>
#include <filesystem>
#include <random>
#include <string>

namespace asl::rl::internal {

/// The generator's state as text (operator<<), for checkpoints.
std::string RngToText(const std::mt19937_64& rng);
/// The inverse. @throws InputError "<source>: rng: ..." for a malformed state.
void RngFromText(std::mt19937_64& rng, const std::string& text, const std::string& source);

/// A seed for env n's episode-seed generator, decorrelated from the run seed (splitmix64).
uint64_t EnvSeed(uint64_t seed, int n);

/// Keeps `header` and the rows of the CSV file whose integer column `column` is below `limit`
/// (resume: drop the rows written after the checkpoint), rewritten atomically; a missing file
/// becomes the header alone. A row with fewer fields than the header, or without its newline,
/// is the partial last write of a killed run and is dropped too.
void TruncateCsv(const std::filesystem::path& path, const char* header, int column, int64_t limit);

/// Removes "<file>.tmp.*" in `folder`: the temporaries of WriteFileAtomically that a run killed
/// mid-write leaves behind (the file itself is then still the previous complete version).
void RemoveStaleTemporaries(const std::filesystem::path& folder, const char* file);

}  // namespace asl::rl::internal
