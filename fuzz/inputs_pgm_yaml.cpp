#include "mapping/map_io.h"

#include "fuzz_inputs.h"

namespace asl::fuzz {

void FuzzPgmYaml(const uint8_t* data, size_t size) {
  const auto [yaml, pgm] =
      SplitAt(std::string_view(reinterpret_cast<const char*>(data), size), "---PGM---\n");
  const std::filesystem::path yaml_path = ScratchDir() / "map.yaml";
  WriteScratch(yaml_path, yaml);
  WriteScratch(ScratchDir() / "map.pgm", pgm);
  ExpectOnlyInputError([&] { mapping::ReadPgmYaml(yaml_path); });
}

}  // namespace asl::fuzz
