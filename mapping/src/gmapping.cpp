#include "mapping/gmapping.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "common/assert.h"
#include "common/error.h"
#include "mapping/resampling.h"

namespace asl::mapping {

/// One node of a particle's trajectory; children point at parents, so particles that share a
/// past share the nodes of it.
struct GMapping::TrajectoryNode {
  Pose2 X_WR;
  /// Shared on purpose: resampled copies of a particle share their whole past.
  std::shared_ptr<TrajectoryNode> parent;
  int depth = 0;

  ~TrajectoryNode() {
    // unlink iteratively: a long chain would otherwise recurse once per node
    std::shared_ptr<TrajectoryNode> next = std::move(parent);
    while (next && next.use_count() == 1) {
      std::shared_ptr<TrajectoryNode> after = std::move(next->parent);
      next = std::move(after);
    }
  }
};

struct GMapping::Particle {
  Pose2 X_WR;
  Pose2 X_WR_at_last_processed;  ///< pose after the last processed scan (proposal prior)
  double log_weight = 0.0;       ///< log-likelihood since the last resampling
  double log_weight_sum = 0.0;   ///< log-likelihood over the particle's whole lineage
  OccupancyGrid map;
  std::shared_ptr<TrajectoryNode> node;
};

GMappingOptions GMappingOptions::Turtlebot() {
  // after turtlebot_navigation's gmapping launch file: a short-range (Kinect-like) scan, a
  // base with good odometry, and more particles
  GMappingOptions options;
  options.particles = 80;
  options.max_range_m = 8.0;
  options.max_urange_m = 6.0;
  options.matcher.max_urange_m = 6.0;
  options.minimum_score = 200.0;
  options.motion = {.srr = 0.01, .srt = 0.02, .str = 0.01, .stt = 0.02};
  options.linear_update_m = 0.5;
  options.angular_update_rad = 0.436;
  return options;
}

namespace {

void Check(bool condition, const std::string& option, const std::string& rule, double value) {
  ThrowUnless(condition, "GMappingOptions." + option + ": must be " + rule + " (got " +
                             std::to_string(value) + ")");
}

}  // namespace

GMapping::GMapping(const GMappingOptions& options) : options_(options), rng_(options.seed) {
  const GMappingOptions& o = options_;
  Check(o.particles >= 1, "particles", ">= 1", o.particles);
  Check(std::isfinite(o.delta_m) && o.delta_m > 0, "delta_m", "> 0", o.delta_m);
  Check(o.matcher.sigma > 0, "matcher.sigma", "> 0", o.matcher.sigma);
  Check(o.matcher.lsigma > 0, "matcher.lsigma", "> 0", o.matcher.lsigma);
  Check(o.matcher.kernel_size >= 0, "matcher.kernel_size", ">= 0", o.matcher.kernel_size);
  Check(o.matcher.lstep_m > 0, "matcher.lstep_m", "> 0", o.matcher.lstep_m);
  Check(o.matcher.astep_rad > 0, "matcher.astep_rad", "> 0", o.matcher.astep_rad);
  Check(o.matcher.iterations >= 0, "matcher.iterations", ">= 0", o.matcher.iterations);
  Check(o.matcher.refine_iterations >= 0, "matcher.refine_iterations", ">= 0",
        o.matcher.refine_iterations);
  Check(o.matcher.lskip >= 0, "matcher.lskip", ">= 0", o.matcher.lskip);
  Check(o.ogain > 0, "ogain", "> 0", o.ogain);
  Check(o.motion.srr >= 0 && o.motion.srt >= 0 && o.motion.str >= 0 && o.motion.stt >= 0,
        "motion.srr/srt/str/stt", ">= 0",
        std::min({o.motion.srr, o.motion.srt, o.motion.str, o.motion.stt}));
  Check(o.linear_update_m >= 0, "linear_update_m", ">= 0", o.linear_update_m);
  Check(o.angular_update_rad >= 0, "angular_update_rad", ">= 0", o.angular_update_rad);
  Check(o.resample_threshold >= 0 && o.resample_threshold <= 1, "resample_threshold", "in [0, 1]",
        o.resample_threshold);
  Check(o.max_range_m > 0, "max_range_m", "> 0", o.max_range_m);
  Check(o.max_urange_m > 0, "max_urange_m", "> 0", o.max_urange_m);
  Check(o.proposal_samples >= 0, "proposal_samples", ">= 0", o.proposal_samples);
  Check(o.snapshot_every >= 0, "snapshot_every", ">= 0", o.snapshot_every);
  // the matcher never uses beams the map update would not register as hits
  options_.matcher.max_urange_m = std::min(options_.matcher.max_urange_m, options_.max_urange_m);

  Particle initial;
  initial.map = OccupancyGrid(o.delta_m);
  particles_.assign(size_t(o.particles), initial);
}

GMapping::~GMapping() = default;

void GMapping::AddOdometry(const Odometry& odometry) {
  if (!last_odometry_) {
    // the map frame starts where the odometry frame is
    for (Particle& p : particles_) p.X_WR = p.X_WR_at_last_processed = odometry.X_OR;
    odometry_at_last_processed_ = odometry.X_OR;
    last_odometry_ = odometry.X_OR;
    return;
  }
  const Pose2 increment = Between(*last_odometry_, odometry.X_OR);
  linear_since_processed_m_ += std::hypot(increment.x, increment.y);
  angular_since_processed_rad_ += std::abs(increment.theta);
  for (Particle& p : particles_) {
    p.X_WR = SampleMotion(options_.motion, p.X_WR, *last_odometry_, odometry.X_OR, rng_);
  }
  last_odometry_ = odometry.X_OR;
}

bool GMapping::ProcessScan(const LaserScan& scan, const Odometry& odometry) {
  AddOdometry(odometry);
  return AddScan(scan);
}

bool GMapping::AddScan(const LaserScan& scan) {
  if (!last_odometry_) {
    Odometry origin;
    origin.time_s = scan.time_s;
    AddOdometry(origin);
  }
  ++scans_;
  const bool due = processed_scans_ == 0 || linear_since_processed_m_ >= options_.linear_update_m ||
                   angular_since_processed_rad_ >= options_.angular_update_rad ||
                   (options_.temporal_update_s >= 0.0 &&
                    scan.time_s - time_of_last_processed_s_ > options_.temporal_update_s);
  if (due) ProcessCurrentScan(scan);
  // one trajectory node per scan, processed or not
  for (Particle& p : particles_) {
    auto node = std::make_shared<TrajectoryNode>();
    node->X_WR = p.X_WR;
    node->depth = p.node ? p.node->depth + 1 : 0;
    node->parent = std::move(p.node);
    p.node = std::move(node);
  }
  if (due && options_.snapshot_every > 0 && processed_scans_ % options_.snapshot_every == 0) {
    auto snapshot = std::make_shared<const MapSnapshot>(Snapshot());
    std::lock_guard<std::mutex> lock(snapshot_mutex_);
    latest_snapshot_ = std::move(snapshot);
  }
  return due;
}

namespace {

// Registers a scan taken at robot pose X_WR: beams at or beyond the scan's range_max (no
// return) or max_range are dropped; beams longer than max_urange clear space up to it but mark
// no wall. With trace_free_space false only the endpoint cells of the wall beams get a hit.
void RegisterScanInGrid(OccupancyGrid& grid, const Pose2& X_WR, const LaserScan& scan,
                        const GMappingOptions& options, bool trace_free_space) {
  const Pose2 X_WL = Compose(X_WR, options.X_RL);
  const Eigen::Vector2d from(X_WL.x, X_WL.y);
  const double c = std::cos(X_WL.theta), s = std::sin(X_WL.theta);
  for (size_t i = 0; i < scan.ranges_m.size(); ++i) {
    double r = scan.ranges_m[i];
    if (!std::isfinite(r) || r <= scan.range_min_m || r >= scan.range_max_m ||
        r > options.max_range_m) {
      continue;
    }
    const bool hit = r < options.max_urange_m;
    if (!hit && !trace_free_space) continue;
    r = std::min(r, options.max_urange_m);
    const double angle = scan.angle_min_rad + double(i) * scan.angle_increment_rad;
    const double ca = std::cos(angle), sa = std::sin(angle);
    const Eigen::Vector2d to(X_WL.x + r * (c * ca - s * sa), X_WL.y + r * (s * ca + c * sa));
    if (trace_free_space) {
      grid.IntegrateBeam(from, to, hit);
    } else {
      const Eigen::Vector2i cell = grid.WorldToCell(to.x(), to.y());
      grid.AddHit(cell.x(), cell.y(), to);
    }
  }
}

}  // namespace

void GMapping::RegisterScan(Particle& particle, const LaserScan& scan) const {
  RegisterScanInGrid(particle.map, particle.X_WR, scan, options_,
                     options_.particle_maps_trace_free_space);
}

OccupancyGrid RenderMap(const std::vector<LaserScan>& scans, const std::vector<Pose2>& X_WR,
                        const GMappingOptions& options) {
  ThrowUnless(scans.size() == X_WR.size(), "RenderMap: " + std::to_string(scans.size()) +
                                               " scans but " + std::to_string(X_WR.size()) +
                                               " poses; pass one pose per scan");
  OccupancyGrid grid(options.delta_m);
  for (size_t i = 0; i < scans.size(); ++i) {
    RegisterScanInGrid(grid, X_WR[i], scans[i], options, true);
  }
  return grid;
}

void GMapping::SampleAroundMode(Particle& particle, const PreparedScan& prepared,
                                const Pose2& prior_mean, const MotionNoiseSigmas& prior_sigmas) {
  // evaluate K poses around the mode, weight them by likelihood × motion prior, fit a Gaussian
  // and draw the particle's pose from it; the weight gets the normaliser η = Σ τ_j
  const int k = options_.proposal_samples;
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const Pose2 mode = particle.X_WR;
  std::vector<Eigen::Vector3d> offsets;
  std::vector<double> log_tau;
  offsets.reserve(k + 1);
  log_tau.reserve(k + 1);
  const double sx = std::max(prior_sigmas.x_m, 1e-3), sy = std::max(prior_sigmas.y_m, 1e-3);
  const double st = std::max(prior_sigmas.theta_rad, 1e-3);
  for (int j = 0; j <= k; ++j) {
    const Eigen::Vector3d offset =
        j == 0 ? Eigen::Vector3d::Zero()
               : Eigen::Vector3d(uniform(rng_) * options_.proposal_range_m,
                                 uniform(rng_) * options_.proposal_range_m,
                                 uniform(rng_) * options_.proposal_range_rad);
    const Pose2 x{mode.x + offset.x(), mode.y + offset.y(),
                  NormalizeAngle(mode.theta + offset.z())};
    const Pose2 d = Between(prior_mean, x);
    const double log_prior =
        -0.5 * (d.x * d.x / (sx * sx) + d.y * d.y / (sy * sy) + d.theta * d.theta / (st * st));
    const ScanLikelihood l = ScanScoreAndLikelihood(particle.map, x, prepared, options_.matcher);
    offsets.push_back(offset);
    log_tau.push_back(l.log_likelihood + log_prior);
  }
  const double max_log = *std::max_element(log_tau.begin(), log_tau.end());
  double eta = 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (size_t j = 0; j < offsets.size(); ++j) {
    const double w = std::exp(log_tau[j] - max_log);
    eta += w;
    mean += w * offsets[j];
  }
  mean /= eta;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (size_t j = 0; j < offsets.size(); ++j) {
    const Eigen::Vector3d e = offsets[j] - mean;
    covariance += std::exp(log_tau[j] - max_log) * e * e.transpose();
  }
  covariance /= eta;
  // keep the fit positive definite when one sample dominates
  covariance.diagonal() += Eigen::Vector3d(1e-8, 1e-8, 1e-8);
  const Eigen::Matrix3d lower = covariance.llt().matrixL();
  std::normal_distribution<double> normal(0.0, 1.0);
  const Eigen::Vector3d draw =
      mean + lower * Eigen::Vector3d(normal(rng_), normal(rng_), normal(rng_));
  particle.X_WR = {mode.x + draw.x(), mode.y + draw.y(), NormalizeAngle(mode.theta + draw.z())};
  const double log_eta = max_log + std::log(eta / double(offsets.size()));
  particle.log_weight += log_eta;
  particle.log_weight_sum += log_eta;
}

void GMapping::ProcessCurrentScan(const LaserScan& scan) {
  if (processed_scans_ > 0) {
    const PreparedScan prepared =
        PrepareScan(scan, options_.X_RL, options_.max_range_m, options_.matcher, options_.delta_m);
    const Pose2 odometry_increment = Between(odometry_at_last_processed_, *last_odometry_);
    const MotionNoiseSigmas prior_sigmas = MotionSigmas(options_.motion, odometry_increment);

    // improved proposal: move each particle to the mode of its own scan match
    for (Particle& p : particles_) {
      const MatchResult match = OptimizePose(p.map, p.X_WR, prepared, options_.matcher);
      if (match.score > options_.minimum_score) p.X_WR = match.X_WR;
      if (options_.proposal_samples > 0) {
        SampleAroundMode(p, prepared, Compose(p.X_WR_at_last_processed, odometry_increment),
                         prior_sigmas);
      } else {
        const ScanLikelihood l = ScanScoreAndLikelihood(p.map, p.X_WR, prepared, options_.matcher);
        p.log_weight += l.log_likelihood;
        p.log_weight_sum += l.log_likelihood;
      }
    }

    // selective resampling when N_eff < threshold · N
    std::vector<double> log_weights;
    log_weights.reserve(particles_.size());
    for (const Particle& p : particles_) log_weights.push_back(p.log_weight);
    const std::vector<double> weights = NormalizeLogWeights(log_weights, options_.ogain);
    last_neff_ = EffectiveSampleSize(weights);
    if (last_neff_ < options_.resample_threshold * double(particles_.size())) {
      const std::vector<int> keep = LowVarianceResample(weights, rng_);
      std::vector<Particle> resampled;
      resampled.reserve(particles_.size());
      for (int index : keep) {
        resampled.push_back(particles_[size_t(index)]);
        resampled.back().log_weight = 0.0;
      }
      particles_ = std::move(resampled);
      ++resamplings_;
    }
  } else {
    last_neff_ = double(particles_.size());
  }

  // map update: each particle registers the scan in its own map at its own pose; the first
  // scan is drawn once, at the common start pose, and shared by all
  if (processed_scans_ == 0) {
    RegisterScan(particles_.front(), scan);
    for (Particle& p : particles_) p.map = particles_.front().map;
  } else {
    for (Particle& p : particles_) RegisterScan(p, scan);
  }
  for (Particle& p : particles_) p.X_WR_at_last_processed = p.X_WR;
  odometry_at_last_processed_ = *last_odometry_;
  time_of_last_processed_s_ = scan.time_s;
  linear_since_processed_m_ = 0.0;
  angular_since_processed_rad_ = 0.0;
  ++processed_scans_;
}

int GMapping::BestParticleIndex() const {
  int best = 0;
  for (size_t i = 1; i < particles_.size(); ++i) {
    if (particles_[i].log_weight_sum > particles_[size_t(best)].log_weight_sum) best = int(i);
  }
  return best;
}

OccupancyGrid GMapping::BestMap() const { return particles_[size_t(BestParticleIndex())].map; }

std::vector<Pose2> GMapping::BestTrajectory() const {
  const Particle& best = particles_[size_t(BestParticleIndex())];
  std::vector<Pose2> trajectory(best.node ? size_t(best.node->depth + 1) : 0);
  for (const TrajectoryNode* node = best.node.get(); node != nullptr; node = node->parent.get()) {
    trajectory[size_t(node->depth)] = node->X_WR;
  }
  return trajectory;
}

std::vector<Pose2> GMapping::ParticlePoses() const {
  std::vector<Pose2> poses;
  poses.reserve(particles_.size());
  for (const Particle& p : particles_) poses.push_back(p.X_WR);
  return poses;
}

std::vector<double> GMapping::Weights() const {
  std::vector<double> log_weights;
  for (const Particle& p : particles_) log_weights.push_back(p.log_weight);
  return NormalizeLogWeights(log_weights, options_.ogain);
}

MapSnapshot GMapping::Snapshot() const {
  MapSnapshot snapshot = particles_[size_t(BestParticleIndex())].map.Snapshot();
  snapshot.trajectory = BestTrajectory();
  snapshot.particle_poses = ParticlePoses();
  snapshot.scans = scans_;
  snapshot.processed_scans = processed_scans_;
  return snapshot;
}

std::shared_ptr<const MapSnapshot> GMapping::LatestSnapshot() const {
  std::lock_guard<std::mutex> lock(snapshot_mutex_);
  return latest_snapshot_;
}

size_t GMapping::MapMemoryBytes() const {
  std::vector<const void*> addresses;
  for (const Particle& p : particles_) p.map.AppendPatchAddresses(addresses);
  std::sort(addresses.begin(), addresses.end());
  const size_t distinct =
      size_t(std::unique(addresses.begin(), addresses.end()) - addresses.begin());
  return distinct * OccupancyGrid::kPatchBytes;
}

}  // namespace asl::mapping
