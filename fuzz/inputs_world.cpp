#include <string>

#include "sim/world_io.h"

#include "fuzz_inputs.h"

namespace asl::fuzz {

void FuzzWorld(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ExpectOnlyInputError([&] { sim::ParseWorld(text, "fuzz.json", ScratchDir()); });
}

}  // namespace asl::fuzz
