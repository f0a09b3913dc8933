#include "common/assert.h"

#include <cstdio>
#include <cstdlib>

namespace asl::internal {

void AssertionFailed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "assertion failed: %s\n  at %s:%d\n", condition, file, line);
  std::fflush(stderr);
  std::abort();
}

}  // namespace asl::internal
