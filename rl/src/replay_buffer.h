#pragma once

// Private: the D3QN experience replay (torch-free).

#include <cstdint>
#include <random>
#include <vector>

namespace asl::rl::internal {

/// What the replay stores per frame.
struct ReplayLayout {
  int envs = 1;          ///< parallel envs, each with its own frame stream
  int frame_size = 0;    ///< floats in one Env frame (channels·height·width)
  int frame_stack = 1;   ///< frames per observation, as ObservationOptions::frame_stack
  int state_size = 0;    ///< floats of the state vector stored with each frame
  int64_t capacity = 0;  ///< transitions kept, summed over envs (>= 2·envs)
};

/// Sampled transitions as flat arrays (B rows each), sized by ReplayBuffer::Sample.
struct ReplayBatch {
  std::vector<float> images;       ///< (B, frame_stack·frame_size) stacked s, values in [0, 1]
  std::vector<float> states;       ///< (B, state_size) of s
  std::vector<int64_t> actions;    ///< (B)
  std::vector<float> rewards;      ///< (B)
  std::vector<float> terminal;     ///< (B) 1 for a true terminal s', else 0
  std::vector<float> next_images;  ///< (B, frame_stack·frame_size) s'
  std::vector<float> next_states;  ///< (B, state_size) of s'
};

/// A ring of frames per env, each frame stored once as bytes: the observation of a transition
/// and the next observation are consecutive frames of the same stream, and a stacked
/// observation is rebuilt from the k frames ending at it. Images are kept as uint8
/// (round(255·x), read back as byte·(1/255): exactly the floats the exploration env makes of
/// the camera's 8-bit RGB; depth is quantised to 1/255 of its range, 1.6 cm at 4 m)
/// so an 80×60 RGB-D frame takes 19.2 kB instead of 76.8 kB; the state vector stays float.
///
/// Stream of env n: BeginEpisode(first obs), AddStep(a, r, terminal, next obs) ... ; after the
/// step that ends an episode, the next BeginEpisode starts a new one, so the final
/// observation of an episode (what s' of its last step is) is stored and never followed by a
/// transition of its own. Frames before an episode's first one are replaced by that first
/// frame when stacking, as the trainer does.
class ReplayBuffer {
 public:
  explicit ReplayBuffer(const ReplayLayout& layout);

  /// Starts an episode of `env` with its first observation (frame_size floats, state_size).
  void BeginEpisode(int env, const float* frame, const float* state);
  /// Records the step of `env` taken in its latest observation, and the observation after it.
  /// @pre BeginEpisode was called for `env`, and no AddStep since the last terminal one.
  void AddStep(int env, int action, float reward, bool terminal, const float* next_frame,
               const float* next_state);

  /// Transitions that can be sampled now.
  int64_t size() const { return transitions_; }
  /// Transitions ever added (not reduced by overwriting).
  int64_t added() const { return added_; }
  const ReplayLayout& layout() const { return layout_; }
  /// Frames the ring of each env holds.
  int64_t frames_per_env() const { return frames_per_env_; }

  /// Draws `batch` transitions uniformly (with replacement) into `out`. @pre size() > 0.
  void Sample(int batch, std::mt19937_64& rng, ReplayBatch& out) const;

 private:
  struct Stream {
    int64_t written = 0;         // frames written (absolute positions 0 .. written − 1)
    int64_t episode_start = -1;  // absolute position of the current episode's first frame
  };
  void WriteFrame(int env, const float* frame, const float* state);
  int64_t Slot(int env, int64_t position) const;
  int64_t Oldest(int env) const;
  bool Sampleable(int env, int64_t position) const;
  void Gather(int env, int64_t position, int row, ReplayBatch& out) const;
  void Stack(int env, int64_t position, float* out) const;

  ReplayLayout layout_;
  int64_t frames_per_env_ = 0;
  std::vector<Stream> streams_;
  // per slot (env·frames_per_env + position % frames_per_env)
  std::vector<uint8_t> pixels_;   // frame_size bytes
  std::vector<float> states_;     // state_size floats
  std::vector<int64_t> starts_;   // absolute position of the frame's episode start
  std::vector<int32_t> actions_;  // the transition leaving this frame
  std::vector<float> rewards_;
  std::vector<uint8_t> terminal_;
  std::vector<uint8_t> has_next_;  // 1: a transition leaves this frame
  int64_t transitions_ = 0;
  int64_t added_ = 0;
};

}  // namespace asl::rl::internal
