// The libFuzzer entry point of one target; ASL_FUZZ_ENTRY names its asl::fuzz function.
#include "fuzz_inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  asl::fuzz::ASL_FUZZ_ENTRY(data, size);
  return 0;
}
