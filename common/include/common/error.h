#pragma once

#include <stdexcept>
#include <string>

namespace asl {

/// Bad external input: a world file, URDF, checkpoint, log, map, option value or CLI flag.
///
/// The message names where (the file and, when there is one, the field or line), what is wrong
/// and how to fix it, e.g. `simple.json: obstacles[3].size[0]: must be > 0 (got -1)`.
/// Thrown by loaders and validating constructors; caught only at the app/CLI boundary.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws `InputError(message)` unless `condition` holds.
inline void ThrowUnless(bool condition, const std::string& message) {
  if (!condition) throw InputError(message);
}

}  // namespace asl
