#include "replay_buffer.h"

#include <algorithm>
#include <cmath>

#include "common/assert.h"

namespace asl::rl::internal {

ReplayBuffer::ReplayBuffer(const ReplayLayout& layout) : layout_(layout) {
  ASL_DEMAND(layout.envs >= 1 && layout.frame_size >= 1 && layout.frame_stack >= 1 &&
             layout.state_size >= 0 && layout.capacity >= 2 * layout.envs);
  // one frame per transition, plus the final frame of the newest episode
  frames_per_env_ = std::max<int64_t>(layout.capacity / layout.envs + 1, layout.frame_stack + 1);
  const size_t slots = static_cast<size_t>(frames_per_env_) * layout.envs;
  streams_.resize(static_cast<size_t>(layout.envs));
  pixels_.assign(slots * layout.frame_size, 0);
  states_.assign(slots * layout.state_size, 0.0f);
  starts_.assign(slots, 0);
  actions_.assign(slots, 0);
  rewards_.assign(slots, 0.0f);
  terminal_.assign(slots, 0);
  has_next_.assign(slots, 0);
}

int64_t ReplayBuffer::Slot(int env, int64_t position) const {
  return static_cast<int64_t>(env) * frames_per_env_ + position % frames_per_env_;
}

int64_t ReplayBuffer::Oldest(int env) const {
  return std::max<int64_t>(0, streams_[env].written - frames_per_env_);
}

void ReplayBuffer::WriteFrame(int env, const float* frame, const float* state) {
  Stream& stream = streams_[env];
  const int64_t slot = Slot(env, stream.written);
  // the frame overwritten here takes the transition leaving it along
  if (stream.written >= frames_per_env_ && has_next_[slot]) --transitions_;
  uint8_t* pixels = pixels_.data() + slot * layout_.frame_size;
  for (int i = 0; i < layout_.frame_size; ++i) {
    const float x = std::isfinite(frame[i]) ? std::clamp(frame[i], 0.0f, 1.0f) : 0.0f;
    pixels[i] = static_cast<uint8_t>(std::lround(x * 255.0f));
  }
  if (layout_.state_size > 0) {
    std::copy_n(state, layout_.state_size, states_.data() + slot * layout_.state_size);
  }
  starts_[slot] = stream.episode_start;
  has_next_[slot] = 0;
  ++stream.written;
}

void ReplayBuffer::BeginEpisode(int env, const float* frame, const float* state) {
  ASL_DEMAND(env >= 0 && env < layout_.envs);
  streams_[env].episode_start = streams_[env].written;
  WriteFrame(env, frame, state);
}

void ReplayBuffer::AddStep(int env, int action, float reward, bool terminal,
                           const float* next_frame, const float* next_state) {
  ASL_DEMAND(env >= 0 && env < layout_.envs);
  Stream& stream = streams_[env];
  ASL_DEMAND(stream.episode_start >= 0 && stream.written > stream.episode_start);
  const int64_t slot = Slot(env, stream.written - 1);
  ASL_DEMAND(!has_next_[slot]);
  actions_[slot] = action;
  rewards_[slot] = reward;
  terminal_[slot] = terminal ? 1 : 0;
  has_next_[slot] = 1;
  WriteFrame(env, next_frame, next_state);
  ++transitions_;
  ++added_;
}

bool ReplayBuffer::Sampleable(int env, int64_t position) const {
  const int64_t oldest = Oldest(env);
  if (position < oldest || position + 1 >= streams_[env].written) return false;
  const int64_t slot = Slot(env, position);
  if (!has_next_[slot]) return false;
  // every frame of the stack ending here must still be in the ring
  const int64_t first = std::max(position - (layout_.frame_stack - 1), starts_[slot]);
  return first >= oldest;
}

void ReplayBuffer::Stack(int env, int64_t position, float* out) const {
  const int k = layout_.frame_stack;
  const int64_t start = starts_[Slot(env, position)];
  constexpr float kScale = 1.0f / 255.0f;
  for (int i = 0; i < k; ++i) {
    const int64_t source = std::max(position - (k - 1) + i, start);
    const uint8_t* pixels = pixels_.data() + Slot(env, source) * layout_.frame_size;
    float* target = out + static_cast<size_t>(i) * layout_.frame_size;
    for (int j = 0; j < layout_.frame_size; ++j) target[j] = pixels[j] * kScale;
  }
}

void ReplayBuffer::Gather(int env, int64_t position, int row, ReplayBatch& out) const {
  const size_t image = static_cast<size_t>(layout_.frame_stack) * layout_.frame_size;
  const size_t s = static_cast<size_t>(layout_.state_size);
  const int64_t slot = Slot(env, position);
  const int64_t next_slot = Slot(env, position + 1);
  Stack(env, position, out.images.data() + row * image);
  Stack(env, position + 1, out.next_images.data() + row * image);
  std::copy_n(states_.data() + slot * s, s, out.states.data() + row * s);
  std::copy_n(states_.data() + next_slot * s, s, out.next_states.data() + row * s);
  out.actions[row] = actions_[slot];
  out.rewards[row] = rewards_[slot];
  out.terminal[row] = terminal_[slot] ? 1.0f : 0.0f;
}

void ReplayBuffer::Sample(int batch, std::mt19937_64& rng, ReplayBatch& out) const {
  ASL_DEMAND(batch >= 1 && transitions_ > 0);
  const size_t image = static_cast<size_t>(layout_.frame_stack) * layout_.frame_size;
  const size_t s = static_cast<size_t>(layout_.state_size);
  const size_t b = static_cast<size_t>(batch);
  out.images.resize(b * image);
  out.next_images.resize(b * image);
  out.states.resize(b * s);
  out.next_states.resize(b * s);
  out.actions.resize(b);
  out.rewards.resize(b);
  out.terminal.resize(b);
  // uniform over the frames held, rejecting the few that start no sampleable transition (an
  // episode's final frame, the newest frame, stacks reaching into overwritten frames)
  int64_t held = 0;
  for (int n = 0; n < layout_.envs; ++n) held += streams_[n].written - Oldest(n);
  std::uniform_int_distribution<int64_t> pick(0, held - 1);
  for (int row = 0; row < batch; ++row) {
    bool found = false;
    for (int attempt = 0; attempt < 10'000 && !found; ++attempt) {
      int64_t index = pick(rng);
      int env = 0;
      while (index >= streams_[env].written - Oldest(env)) {
        index -= streams_[env].written - Oldest(env);
        ++env;
      }
      const int64_t position = Oldest(env) + index;
      if (!Sampleable(env, position)) continue;
      Gather(env, position, row, out);
      found = true;
    }
    ASL_DEMAND(found);
  }
}

}  // namespace asl::rl::internal
