#include "sim/robot_model.h"

#include "fuzz_inputs.h"

namespace asl::fuzz {

void FuzzUrdf(const uint8_t* data, size_t size) {
  const std::filesystem::path path = ScratchDir() / "robot.urdf";
  WriteScratch(path, std::string_view(reinterpret_cast<const char*>(data), size));
  ExpectOnlyInputError([&] { sim::LoadRobotModel(path); });
}

}  // namespace asl::fuzz
