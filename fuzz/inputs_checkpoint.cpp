#include <string>

#include <zlib.h>

#include "rl/checkpoint.h"

#include "fuzz_inputs.h"

namespace asl::fuzz {
namespace {

uint32_t Crc32(std::string_view bytes) {
  return static_cast<uint32_t>(
      crc32(0L, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size())));
}

}  // namespace

void FuzzCheckpoint(const uint8_t* data, size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::string file;
  if (!input.empty() && input[0] == 'F') {
    // "F<header JSON>---PAYLOAD---\n<payload>": framed here with correct sizes and checksums,
    // so the fuzzer reaches the JSON header and the tensor index behind the CRC-32 checks.
    const auto [header, payload] = SplitAt(input.substr(1), "---PAYLOAD---\n");
    file = "ASL-RL-CHECKPOINT 1\n" + std::to_string(header.size()) + " " +
           std::to_string(payload.size()) + " " + std::to_string(Crc32(header)) + " " +
           std::to_string(Crc32(payload)) + "\n";
    file.append(header);
    file.append(payload);
  } else {
    file.assign(input);  // the raw file: magic line, size line, checksums
  }
  const std::filesystem::path path = ScratchDir() / "fuzz.ckpt";
  WriteScratch(path, file);
  ExpectOnlyInputError([&] { rl::LoadCheckpoint(path); });
}

}  // namespace asl::fuzz
