#include <malloc.h>

#include "rl/trainer.h"

#include "agent.h"

namespace asl::rl {

void PrepareProcessForTraining() {
  // big tensors are reused every minibatch; without these glibc unmaps and re-faults them
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

double MeasureSgemmGflops(int threads, int size, double min_seconds) {
  return internal::MeasureMatmulGflops(threads, size, min_seconds);
}

}  // namespace asl::rl
