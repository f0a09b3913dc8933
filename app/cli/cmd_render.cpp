// asl render: draws one camera frame of a world with the robot at a given pose and writes the
// colour and depth images as PNG files (a debugging aid for worlds, the camera and the renderer).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/cli.h"
#include "common/atomic_file.h"
#include "sim/camera.h"
#include "sim/ground_truth.h"
#include "sim/image_io.h"
#include "sim/render_scene.h"
#include "sim/robot_model.h"
#include "sim/world_io.h"

namespace {

// frame.png -> frame_depth.png (same folder)
std::filesystem::path DepthPath(const std::filesystem::path& rgb_path) {
  std::filesystem::path depth = rgb_path;
  depth.replace_filename(rgb_path.stem().string() + "_depth" + rgb_path.extension().string());
  return depth;
}

// Fails before anything is drawn or written when `path`'s folder is missing, so that one bad
// output path never leaves the other outputs behind.
void RequireOutputFolder(const std::filesystem::path& path, const std::string& flag) {
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
  asl::ThrowUnless(std::filesystem::is_directory(folder),
                   path.string() + ": cannot write " + flag + ": folder '" + folder.string() +
                       "' does not exist or is not a folder (create it first)");
}

int RunRenderCommand(asl::cli::Arguments& args) {
  const std::filesystem::path world_path = args.String("--world", "a world file (JSON)");
  const std::vector<double> pose = args.Numbers("--pose", 3);
  const std::string camera_kind = args.Choice("--camera", {"kinect", "viewer"}, "kinect");
  const std::string view = args.Choice("--view", {"follow", "overview"}, "follow");
  const long long width = args.Integer("--width", camera_kind == "kinect" ? 320 : 640);
  const long long height = args.Integer("--height", camera_kind == "kinect" ? 240 : 480);
  const double time_s = args.Number("--time", 0.0);
  const std::filesystem::path out = args.String("--out", "frame.png", "the colour PNG to write");
  const std::string depth_format = args.Choice("--depth-format", {"mm16", "gray8"}, "mm16");
  const std::optional<std::string> urdf = args.Optional("--urdf");
  const std::optional<std::string> ground_truth_path = args.Optional("--ground-truth");
  const bool json = args.Switch("--json");
  args.Finish();
  asl::ThrowUnless(width >= 1 && width <= 8192 && height >= 1 && height <= 8192,
                   "asl render: --width and --height must be in [1, 8192] pixels");
  asl::ThrowUnless(std::isfinite(pose[0]) && std::isfinite(pose[1]) && std::isfinite(pose[2]),
                   "asl render: --pose x,y,theta must be finite (m, m, rad)");
  asl::ThrowUnless(std::isfinite(time_s), "asl render: --time must be finite (s)");
  RequireOutputFolder(out, "--out");
  if (ground_truth_path) RequireOutputFolder(*ground_truth_path, "--ground-truth");

  const asl::sim::WorldSpec world = asl::sim::LoadWorld(world_path);
  const asl::sim::RobotModel robot = asl::sim::LoadRobotModel(
      urdf ? std::filesystem::path(*urdf) : asl::sim::DefaultTurtlebotUrdf());
  asl::sim::RenderScene scene(world, robot);
  scene.SetObstacleTime(time_s);
  const asl::sim::Pose2 X_WR{pose[0], pose[1], pose[2]};
  const Eigen::Isometry3d X_WB = asl::sim::ToIsometry(X_WR);
  scene.SetRobotPose(X_WB);

  // draw
  const auto start = std::chrono::steady_clock::now();
  asl::sim::RgbdImage image;
  double max_depth_m = 4.0;
  if (camera_kind == "kinect") {
    asl::sim::KinectCamera camera(
        robot, asl::sim::KinectOptions{.width = int(width), .height = int(height)});
    image = camera.Capture(scene, X_WB);
    max_depth_m = camera.options().max_depth_m;
  } else {
    asl::sim::ViewerCamera camera(
        asl::sim::ViewerOptions{.width = int(width), .height = int(height)});
    const Eigen::Isometry3d X_WC =
        view == "follow"
            ? asl::sim::ViewerCamera::FollowPose({}, X_WR)
            : asl::sim::ViewerCamera::OrbitPose(asl::sim::ViewerCamera::Overview(world));
    image = camera.Render(scene, X_WC);
    max_depth_m = 0.0;
    for (float d : image.depth_m) {
      if (std::isfinite(d)) max_depth_m = std::max(max_depth_m, double(d));
    }
    max_depth_m = std::max(max_depth_m, 1.0);
  }
  const double render_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  // the ground truth as an image: occupied black, reachable white, the rest gray; north up.
  // Computed before anything is written: a world with no free spawn fails here, leaving no files.
  size_t reachable_cells = 0;
  std::string ground_truth_png;
  if (ground_truth_path) {
    const asl::sim::GroundTruthGrid grid = asl::sim::ComputeGroundTruth(world);
    std::vector<uint16_t> samples(static_cast<size_t>(grid.width) * grid.height);
    for (int iy = 0; iy < grid.height; ++iy) {
      for (int ix = 0; ix < grid.width; ++ix) {
        const size_t cell = grid.Index(ix, iy);
        samples[static_cast<size_t>(grid.height - 1 - iy) * grid.width + ix] =
            grid.occupied[cell] ? 0 : (grid.reachable[cell] ? 255 : 160);
      }
    }
    reachable_cells = grid.ReachableCount();
    ground_truth_png = asl::sim::EncodePng(grid.width, grid.height, 1, 8, samples);
  }

  // write
  const std::filesystem::path depth_path = DepthPath(out);
  asl::sim::WriteRgbPng(out, image);
  asl::sim::WriteDepthPng(depth_path, image,
                          depth_format == "mm16" ? asl::sim::DepthPngFormat::kMillimetres16
                                                 : asl::sim::DepthPngFormat::kGray8,
                          max_depth_m);
  if (ground_truth_path) asl::WriteFileAtomically(*ground_truth_path, ground_truth_png);

  size_t valid = 0;
  for (float d : image.depth_m) valid += (std::isfinite(d) && d > 0.0f) ? 1 : 0;
  const double valid_fraction = double(valid) / double(image.depth_m.size());

  if (json) {
    asl::cli::PrintJson({{"world", world_path.string()},
                         {"camera", camera_kind},
                         {"view", camera_kind == "viewer" ? view : "robot"},
                         {"pose", pose},
                         {"time_s", time_s},
                         {"width", image.width},
                         {"height", image.height},
                         {"rgb", out.string()},
                         {"depth", depth_path.string()},
                         {"depth_format", depth_format},
                         {"valid_depth_fraction", valid_fraction},
                         {"render_ms", render_ms},
                         {"ground_truth", ground_truth_path.value_or("")},
                         {"reachable_cells", reachable_cells}});
  } else {
    std::printf("%s camera, %dx%d, %.1f%% pixels with depth, drawn in %.2f ms\n",
                camera_kind.c_str(), image.width, image.height, 100.0 * valid_fraction, render_ms);
    std::printf("wrote %s\nwrote %s\n", out.c_str(), depth_path.c_str());
    if (ground_truth_path) {
      std::printf("wrote %s (ground truth: %zu reachable cells of 0.05 m)\n",
                  ground_truth_path->c_str(), reachable_cells);
    }
  }
  return 0;
}

const bool registered = asl::cli::RegisterCommand({
    .name = "render",
    .summary = "draw one camera frame of a world and write RGB and depth PNGs",
    .usage =
        "asl render --world W --pose x,y,theta [--camera kinect|viewer] [--view follow|overview]\n"
        "           [--width N --height N] [--time T] [--out frame.png] [--depth-format "
        "mm16|gray8]\n"
        "           [--urdf F] [--ground-truth gt.png] [--json]\n"
        "  kinect: the robot's camera at the URDF's camera_rgb_optical_frame (57 x 43 degrees,\n"
        "  default 320x240; depth 0.4-4 m, 0 elsewhere); the robot's own body is not drawn.\n"
        "  viewer: a free camera that draws the robot too, following it from behind or looking\n"
        "  at the whole world (default 640x480). Moving obstacles are where they are at --time.\n"
        "  Writes <out> (8-bit RGB) and <out stem>_depth.png: 16-bit millimetres (mm16, 0 = no\n"
        "  reading, as ROS/OpenNI) or 8-bit gray for eyes (gray8: near white, far dark).\n"
        "  --ground-truth writes the world's ground-truth grid (0.05 m cells cut at the lidar's\n"
        "  height): occupied black, reachable from the spawn for the robot's radius white.",
    .run = RunRenderCommand,
});

}  // namespace
