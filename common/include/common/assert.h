#pragma once

/// @file
/// Assertions for programmer errors (broken invariants), never for bad input.
///
/// - `ASL_DEMAND(cond)` is always on.
/// - `ASL_ASSERT(cond)` is on when `ASL_ENABLE_ASSERT` is defined (the default in every preset).
/// Both print the condition, file and line to stderr and abort. Bad external input (a file, a
/// flag, an argument of a public function) throws `asl::InputError` instead (common/error.h).

namespace asl::internal {
[[noreturn]] void AssertionFailed(const char* condition, const char* file, int line);
}  // namespace asl::internal

#define ASL_DEMAND(condition)                                           \
  do {                                                                  \
    if (!(condition)) {                                                 \
      ::asl::internal::AssertionFailed(#condition, __FILE__, __LINE__); \
    }                                                                   \
  } while (false)

#ifdef ASL_ENABLE_ASSERT
#define ASL_ASSERT(condition) ASL_DEMAND(condition)
#else
#define ASL_ASSERT(condition) \
  do {                        \
  } while (false)
#endif
