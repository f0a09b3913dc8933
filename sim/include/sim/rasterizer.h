#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/render_scene.h"

/// @file
/// A CPU z-buffer rasterizer: perspective pinhole camera, per-object bounding-sphere frustum
/// culling, back-face culling, near-plane clipping, flat Lambert + ambient shading, and a
/// depth image in metres. Headless and deterministic; no GL context.

namespace asl::sim {

/// An RGB-D image in the simple layout the RL code takes.
struct RgbdImage {
  int width = 0;               ///< pixels
  int height = 0;              ///< pixels
  std::vector<uint8_t> rgb;    ///< row-major H x W x 3, 8-bit per channel
  std::vector<float> depth_m;  ///< row-major H x W: z along the optical axis (m)

  /// The colour of pixel (u = column, v = row).
  const uint8_t* Rgb(int u, int v) const { return &rgb[3 * (static_cast<size_t>(v) * width + u)]; }
  /// The depth of pixel (u = column, v = row) (m).
  float Depth(int u, int v) const { return depth_m[static_cast<size_t>(v) * width + u]; }
};

/// A pinhole camera. Pixel (u, v) covers [u, u+1) x [v, v+1); its centre (u + 0.5, v + 0.5)
/// sees the ray through ((u + 0.5 - cx) / fx, (v + 0.5 - cy) / fy, 1) in the optical frame
/// (z forward, x right, y down).
struct CameraIntrinsics {
  int width = 80;        ///< pixels
  int height = 60;       ///< pixels
  double fx = 73.7;      ///< focal length in pixels along x
  double fy = 76.1;      ///< focal length in pixels along y
  double cx = 40.0;      ///< principal point (pixels from the left edge)
  double cy = 30.0;      ///< principal point (pixels from the top edge)
  double near_m = 0.05;  ///< near clipping plane (m); geometry closer is cut away
  double far_m = 50.0;   ///< objects entirely beyond are culled (m)

  /// Intrinsics for a field of view (full angles, degrees) centred on the image.
  static CameraIntrinsics FromFieldOfView(int width, int height, double horizontal_fov_deg,
                                          double vertical_fov_deg);
};

/// Which objects to draw.
struct RasterFilter {
  bool draw_robot = false;  ///< the robot's own camera leaves its body out
  bool draw_floor = true;
};

/// Counters of the last frame, for tests and benchmarks.
struct RasterStats {
  int objects_drawn = 0;
  int objects_culled = 0;     ///< by the bounding-sphere frustum test
  int triangles_drawn = 0;    ///< after back-face culling and clipping
  int triangles_clipped = 0;  ///< cut by the near plane
};

/// Draws a RenderScene into an RgbdImage. Holds scratch buffers, so one per thread.
class Rasterizer {
 public:
  /// @throws InputError when the intrinsics are not positive and finite.
  explicit Rasterizer(const CameraIntrinsics& intrinsics);

  /// Renders the scene seen from the optical frame `X_WC` (z forward, x right, y down).
  /// Pixels that see no surface get the sky colour and depth +infinity.
  /// `image` is resized to the intrinsics; reusing one image avoids allocation.
  void Render(const RenderScene& scene, const Eigen::Isometry3d& X_WC, const RasterFilter& filter,
              RgbdImage& image);

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  const RasterStats& stats() const { return stats_; }

 private:
  void DrawTriangle(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                    uint32_t color);

  CameraIntrinsics intrinsics_;
  // Per pixel: 1/z (0 where nothing is drawn) and the winning colour packed as 0x00BBGGRR;
  // expanded into the image once at the end, so the inner loop stores two words per pixel.
  std::vector<float> inverse_depth_;
  std::vector<uint32_t> color_;
  std::vector<Eigen::Vector3f> vertices_C_;
  RasterStats stats_;
};

}  // namespace asl::sim
