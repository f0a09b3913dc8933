#include <string>

#include "mapping/carmen_log.h"

#include "fuzz_inputs.h"

namespace asl::fuzz {

void FuzzCarmen(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ExpectOnlyInputError([&] { mapping::ParseCarmenLog(text, "fuzz.log"); });
}

}  // namespace asl::fuzz
