#include "rl/checkpoint.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <sstream>

#include <zlib.h>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/json_reader.h"

namespace asl::rl {
namespace {

constexpr const char* kMagic = "ASL-RL-CHECKPOINT 1";

static_assert(std::endian::native == std::endian::little, "checkpoints store little-endian floats");

uint32_t Crc32(std::string_view bytes) {
  return static_cast<uint32_t>(
      crc32(0L, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size())));
}

/// The array of strings at `key` of `object`.
std::vector<std::string> StringsAt(JsonObject& object, std::string_view key) {
  JsonArray array = object.Array(key);
  std::vector<std::string> out;
  for (size_t i = 0; i < array.size(); ++i) out.push_back(array[i].AsString());
  return out;
}

}  // namespace

void SaveCheckpoint(const std::filesystem::path& path, const Checkpoint& c) {
  nlohmann::json tensors = nlohmann::json::array();
  std::string payload;
  size_t total = 0;
  for (const NamedTensor& t : c.tensors) total += t.values.size() * sizeof(float);
  payload.reserve(total);
  for (const NamedTensor& t : c.tensors) {
    tensors.push_back({{"name", t.name}, {"shape", t.shape}, {"offset", payload.size()}});
    payload.append(reinterpret_cast<const char*>(t.values.data()), t.values.size() * sizeof(float));
  }
  nlohmann::json header = {
      {"options", ToJson(c.options)},
      {"input",
       {{"channels", c.input.channels},
        {"height", c.input.height},
        {"width", c.input.width},
        {"state_size", c.input.state_size}}},
      {"env_channels", c.env_channels},
      {"progress",
       {{"updates", c.progress.updates},
        {"env_steps", c.progress.env_steps},
        {"episodes", c.progress.episodes},
        {"elapsed_s", c.progress.elapsed_s}}},
      {"rng", {{"trainer", c.trainer_rng}, {"envs", c.env_rngs}}},
      {"transfer",
       {{"copied", c.transfer.copied},
        {"skipped", c.transfer.skipped},
        {"copied_names", c.transfer.copied_names},
        {"skipped_names", c.transfer.skipped_names},
        {"inflated_names", c.transfer.inflated_names}}},
      {"tensors", tensors},
  };
  if (!c.env.is_null()) header["env"] = c.env;
  const std::string header_text = header.dump();
  std::ostringstream file;
  file << kMagic << "\n"
       << header_text.size() << " " << payload.size() << " " << Crc32(header_text) << " "
       << Crc32(payload) << "\n"
       << header_text << payload;
  WriteFileAtomically(path, file.str());
}

Checkpoint LoadCheckpoint(const std::filesystem::path& path) {
  const std::string name = path.string();
  const std::string bytes = ReadFile(path);
  auto fail = [&](const std::string& message) -> void { throw InputError(name + ": " + message); };

  // the two text lines: magic, then sizes and checksums
  const size_t magic_end = bytes.find('\n');
  if (magic_end == std::string::npos || bytes.compare(0, magic_end, kMagic) != 0) {
    fail("not an Active SLAM Studio RL checkpoint (expected a first line '" + std::string(kMagic) +
         "'; pass a .ckpt written by asl train)");
  }
  const size_t sizes_end = bytes.find('\n', magic_end + 1);
  if (sizes_end == std::string::npos) fail("truncated checkpoint header (the file is damaged)");
  std::istringstream sizes(bytes.substr(magic_end + 1, sizes_end - magic_end - 1));
  size_t header_size = 0, payload_size = 0;
  uint32_t header_crc = 0, payload_crc = 0;
  if (!(sizes >> header_size >> payload_size >> header_crc >> payload_crc)) {
    fail("malformed size line in the checkpoint header (the file is damaged)");
  }
  const size_t header_begin = sizes_end + 1;
  // compared without the sum, which a damaged size line could make wrap around
  const size_t available = bytes.size() - header_begin;
  if (header_size > available || payload_size != available - header_size) {
    fail("file has " + std::to_string(bytes.size()) + " bytes, the header announces " +
         std::to_string(header_begin) + " + " + std::to_string(header_size) + " + " +
         std::to_string(payload_size) + " (truncated or damaged; use an earlier checkpoint)");
  }
  const std::string_view header_text(bytes.data() + header_begin, header_size);
  const std::string_view payload(bytes.data() + header_begin + header_size, payload_size);
  if (Crc32(header_text) != header_crc) fail("header checksum mismatch (the file is damaged)");
  if (Crc32(payload) != payload_crc) {
    fail("tensor data checksum mismatch (the file is damaged; use an earlier checkpoint)");
  }

  // the JSON header
  const nlohmann::json header = ParseJsonText(header_text, name);
  Checkpoint c;
  JsonObject top(header, name, "");
  c.options = TrainerOptionsFromJson(top.Get("options").raw(), name + " (options)");
  JsonObject input = top.Object("input");
  c.input.channels = static_cast<int>(input.Integer("channels"));
  c.input.height = static_cast<int>(input.Integer("height"));
  c.input.width = static_cast<int>(input.Integer("width"));
  c.input.state_size = static_cast<int>(input.Integer("state_size"));
  input.Finish();
  c.env_channels = static_cast<int>(top.Integer("env_channels"));
  JsonObject progress = top.Object("progress");
  c.progress.updates = progress.Integer("updates");
  c.progress.env_steps = progress.Integer("env_steps");
  c.progress.episodes = progress.Integer("episodes");
  c.progress.elapsed_s = progress.Number("elapsed_s");
  progress.Finish();
  JsonObject rng = top.Object("rng");
  c.trainer_rng = rng.String("trainer");
  c.env_rngs = StringsAt(rng, "envs");
  rng.Finish();
  if (top.Has("transfer")) {
    JsonObject transfer = top.Object("transfer");
    c.transfer.copied = static_cast<int>(transfer.Integer("copied"));
    c.transfer.skipped = static_cast<int>(transfer.Integer("skipped"));
    c.transfer.copied_names = StringsAt(transfer, "copied_names");
    c.transfer.skipped_names = StringsAt(transfer, "skipped_names");
    c.transfer.inflated_names = StringsAt(transfer, "inflated_names");
    transfer.Finish();
  }
  if (top.Has("env")) {
    c.env = top.Get("env").raw();
    if (!c.env.is_object()) fail("\"env\" must be an object (the run's env options)");
  }
  JsonArray tensors = top.Array("tensors");
  for (size_t i = 0; i < tensors.size(); ++i) {
    JsonObject entry = tensors[i].AsObject();
    NamedTensor t;
    t.name = entry.String("name");
    // every dimension a whole number, the element count computed without overflow
    size_t count = 1;
    for (double d : entry.Numbers("shape")) {
      if (!(d >= 0.0 && d <= 2147483648.0 && d == std::floor(d))) {
        fail("tensor '" + t.name + "': shape entry " + std::to_string(d) +
             " is not a whole number in [0, 2^31] (the file is damaged)");
      }
      t.shape.push_back(static_cast<int64_t>(d));
      if (__builtin_mul_overflow(count, static_cast<size_t>(d), &count)) {
        fail("tensor '" + t.name + "' lies outside the tensor data (the file is damaged)");
      }
    }
    const long long offset = entry.Integer("offset");
    entry.Finish();
    if (offset < 0 || static_cast<unsigned long long>(offset) > payload.size() ||
        count > (payload.size() - static_cast<size_t>(offset)) / sizeof(float)) {
      fail("tensor '" + t.name + "' lies outside the tensor data (the file is damaged)");
    }
    t.values.resize(static_cast<size_t>(count));
    std::memcpy(t.values.data(), payload.data() + offset, t.values.size() * sizeof(float));
    c.tensors.push_back(std::move(t));
  }
  top.Finish();
  return c;
}

}  // namespace asl::rl
