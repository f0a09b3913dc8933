#include "sim/rasterizer.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "common/error.h"

namespace asl::sim {
namespace {

// An edge function w(x, y) = a x + b y + c of a directed screen edge p -> q, positive on its
// left in image coordinates. It is computed from the endpoints in a canonical order and
// negated when needed, so that two triangles sharing an edge get exactly opposite functions:
// every pixel centre on the edge then belongs to at least one of them (no cracks).
struct Edge {
  float a = 0.0f, b = 0.0f, c = 0.0f;
  float operator()(float x, float y) const { return a * x + b * y + c; }
};

uint32_t Pack(const std::array<uint8_t, 3>& rgb) {
  return uint32_t{rgb[0]} | uint32_t{rgb[1]} << 8 | uint32_t{rgb[2]} << 16;
}

Edge MakeEdge(const Eigen::Vector2f& p, const Eigen::Vector2f& q) {
  const bool canonical = p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
  const Eigen::Vector2f& s = canonical ? p : q;
  const Eigen::Vector2f& t = canonical ? q : p;
  Edge e;
  e.a = -(t.y() - s.y());
  e.b = t.x() - s.x();
  e.c = -(e.a * s.x() + e.b * s.y());
  if (!canonical) {
    e.a = -e.a;
    e.b = -e.b;
    e.c = -e.c;
  }
  return e;
}

}  // namespace

CameraIntrinsics CameraIntrinsics::FromFieldOfView(int width, int height, double horizontal_fov_deg,
                                                   double vertical_fov_deg) {
  ThrowUnless(width > 0 && height > 0 && horizontal_fov_deg > 0.0 && horizontal_fov_deg < 180.0 &&
                  vertical_fov_deg > 0.0 && vertical_fov_deg < 180.0,
              "camera: width and height must be > 0 and fields of view in (0, 180) degrees");
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = 0.5 * width / std::tan(0.5 * horizontal_fov_deg * M_PI / 180.0);
  k.fy = 0.5 * height / std::tan(0.5 * vertical_fov_deg * M_PI / 180.0);
  k.cx = 0.5 * width;
  k.cy = 0.5 * height;
  return k;
}

Rasterizer::Rasterizer(const CameraIntrinsics& intrinsics) : intrinsics_(intrinsics) {
  const CameraIntrinsics& k = intrinsics;
  ThrowUnless(k.width > 0 && k.height > 0 && k.width <= 16384 && k.height <= 16384,
              "camera: width and height must be in [1, 16384] pixels");
  ThrowUnless(std::isfinite(k.fx) && std::isfinite(k.fy) && k.fx > 0.0 && k.fy > 0.0 &&
                  std::isfinite(k.cx) && std::isfinite(k.cy),
              "camera: fx, fy must be positive and cx, cy finite");
  ThrowUnless(std::isfinite(k.near_m) && k.near_m > 0.0 && k.far_m > k.near_m,
              "camera: need 0 < near_m < far_m");
}

void Rasterizer::Render(const RenderScene& scene, const Eigen::Isometry3d& X_WC,
                        const RasterFilter& filter, RgbdImage& image) {
  const CameraIntrinsics& k = intrinsics_;
  const size_t pixels = static_cast<size_t>(k.width) * k.height;
  image.width = k.width;
  image.height = k.height;
  image.rgb.resize(3 * pixels);
  image.depth_m.resize(pixels);
  inverse_depth_.assign(pixels, 0.0f);
  stats_ = {};

  // background: the sky colour, no surface
  const Color& sky = scene.lighting().sky_color;
  const auto to8 = [](float v) {
    return static_cast<uint32_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255));
  };
  color_.assign(pixels, to8(sky.r) | to8(sky.g) << 8 | to8(sky.b) << 16);

  // the frustum's side planes through the optical centre, unit normals pointing outwards
  const auto near = static_cast<float>(k.near_m);
  const auto far = static_cast<float>(k.far_m);
  const float x_left = static_cast<float>(-k.cx / k.fx);
  const float x_right = static_cast<float>((k.width - k.cx) / k.fx);
  const float y_top = static_cast<float>(-k.cy / k.fy);
  const float y_bottom = static_cast<float>((k.height - k.cy) / k.fy);
  const Eigen::Vector3f planes[4] = {Eigen::Vector3f(1.0f, 0.0f, -x_right).normalized(),
                                     Eigen::Vector3f(-1.0f, 0.0f, x_left).normalized(),
                                     Eigen::Vector3f(0.0f, 1.0f, -y_bottom).normalized(),
                                     Eigen::Vector3f(0.0f, -1.0f, y_top).normalized()};

  const Eigen::Isometry3f X_CW = X_WC.inverse().cast<float>();
  for (const RenderObject& object : scene.objects()) {
    if (object.kind == RenderObjectKind::kRobot && !filter.draw_robot) continue;
    if (object.kind == RenderObjectKind::kFloor && !filter.draw_floor) continue;
    const Eigen::Isometry3f X_CO = X_CW * object.X_WO;

    // per-object frustum culling with the bounding sphere
    const Eigen::Vector3f center_C = X_CO * object.sphere_center;
    const float radius = object.sphere_radius_m;
    bool outside = center_C.z() + radius < near || center_C.z() - radius > far;
    for (const Eigen::Vector3f& n : planes) outside = outside || n.dot(center_C) > radius;
    if (outside) {
      ++stats_.objects_culled;
      continue;
    }
    ++stats_.objects_drawn;

    // the camera in the object frame, for back-face culling before any transform
    const Eigen::Vector3f camera_O = X_CO.inverse().translation();
    vertices_C_.resize(object.vertices.size());
    for (size_t i = 0; i < object.vertices.size(); ++i) vertices_C_[i] = X_CO * object.vertices[i];

    for (size_t t = 0; t < object.triangles.size(); ++t) {
      const auto& tri = object.triangles[t];
      if (object.normals[t].dot(object.vertices[tri[0]] - camera_O) >= 0.0f) continue;
      const Eigen::Vector3f& a = vertices_C_[tri[0]];
      const Eigen::Vector3f& b = vertices_C_[tri[1]];
      const Eigen::Vector3f& c = vertices_C_[tri[2]];
      const int in_front = (a.z() >= near) + (b.z() >= near) + (c.z() >= near);
      if (in_front == 0) continue;
      if (in_front == 3) {
        DrawTriangle(a, b, c, Pack(object.shaded[t]));
        continue;
      }
      // near-plane clipping (Sutherland-Hodgman on one plane): 3 or 4 vertices remain
      ++stats_.triangles_clipped;
      Eigen::Vector3f polygon[4];
      int count = 0;
      const Eigen::Vector3f* input[3] = {&a, &b, &c};
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3f& p = *input[i];
        const Eigen::Vector3f& q = *input[(i + 1) % 3];
        const bool p_in = p.z() >= near;
        const bool q_in = q.z() >= near;
        if (p_in) polygon[count++] = p;
        if (p_in != q_in) {
          const float s = (near - p.z()) / (q.z() - p.z());
          polygon[count] = p + s * (q - p);
          polygon[count++].z() = near;
        }
      }
      for (int i = 1; i + 1 < count; ++i) {
        DrawTriangle(polygon[0], polygon[i], polygon[i + 1], Pack(object.shaded[t]));
      }
    }
  }

  // expand: depth in metres, colour to 8-bit RGB
  const float* __restrict inverse = inverse_depth_.data();
  const uint32_t* __restrict packed = color_.data();
  float* __restrict depth = image.depth_m.data();
  uint8_t* __restrict rgb = image.rgb.data();
  // 1/z is 0 where nothing was drawn, and 1 / 0 is +infinity: no branch, so it vectorizes
  static_assert(std::numeric_limits<float>::is_iec559);
  for (size_t i = 0; i < pixels; ++i) depth[i] = 1.0f / inverse[i];
  // one 4-byte store per pixel (R, G, B, 0 in little-endian order); the next pixel overwrites
  // the 0, and the last pixel is written byte by byte
  static_assert(std::endian::native == std::endian::little);
  for (size_t i = 0; i + 1 < pixels; ++i) std::memcpy(rgb + 3 * i, packed + i, 4);
  if (pixels > 0) {
    const uint32_t last = packed[pixels - 1];
    rgb[3 * pixels - 3] = static_cast<uint8_t>(last);
    rgb[3 * pixels - 2] = static_cast<uint8_t>(last >> 8);
    rgb[3 * pixels - 1] = static_cast<uint8_t>(last >> 16);
  }
}

void Rasterizer::DrawTriangle(const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                              const Eigen::Vector3f& c, uint32_t color) {
  const CameraIntrinsics& k = intrinsics_;
  const auto fx = static_cast<float>(k.fx);
  const auto fy = static_cast<float>(k.fy);
  const auto cx = static_cast<float>(k.cx);
  const auto cy = static_cast<float>(k.cy);

  // project: screen position and 1/z, which is linear in screen space
  const float iz[3] = {1.0f / a.z(), 1.0f / b.z(), 1.0f / c.z()};
  const Eigen::Vector2f s[3] = {{fx * a.x() * iz[0] + cx, fy * a.y() * iz[0] + cy},
                                {fx * b.x() * iz[1] + cx, fy * b.y() * iz[1] + cy},
                                {fx * c.x() * iz[2] + cx, fy * c.y() * iz[2] + cy}};
  Edge e[3] = {MakeEdge(s[1], s[2]), MakeEdge(s[2], s[0]), MakeEdge(s[0], s[1])};
  float area = e[0](s[0].x(), s[0].y());
  if (area < 0.0f) {
    for (Edge& edge : e) {
      edge.a = -edge.a;
      edge.b = -edge.b;
      edge.c = -edge.c;
    }
    area = -area;
  }
  if (!(area > 1e-9f)) return;

  // rows whose pixel centres (v + 0.5) can be inside
  const float min_y = std::min({s[0].y(), s[1].y(), s[2].y()});
  const float max_y = std::max({s[0].y(), s[1].y(), s[2].y()});
  const int row_begin = std::max(0, static_cast<int>(std::ceil(min_y - 0.5f)));
  const int row_end = std::min(k.height - 1, static_cast<int>(std::floor(max_y - 0.5f)));
  if (row_begin > row_end) return;
  const float min_x = std::min({s[0].x(), s[1].x(), s[2].x()});
  const float max_x = std::max({s[0].x(), s[1].x(), s[2].x()});
  const int col_lo = std::max(0, static_cast<int>(std::ceil(min_x - 0.5f)));
  const int col_hi = std::min(k.width - 1, static_cast<int>(std::floor(max_x - 0.5f)));
  if (col_lo > col_hi) return;
  ++stats_.triangles_drawn;

  // 1/z as a plane over the screen: sum of the barycentric weights times the vertices' 1/z
  const float inv_area = 1.0f / area;
  const float dz_dx = (e[0].a * iz[0] + e[1].a * iz[1] + e[2].a * iz[2]) * inv_area;
  const float dz_dy = (e[0].b * iz[0] + e[1].b * iz[1] + e[2].b * iz[2]) * inv_area;
  const float dz_0 = (e[0].c * iz[0] + e[1].c * iz[1] + e[2].c * iz[2]) * inv_area;

  // 1/a per edge: for a shared edge both triangles hold exactly negated a, b, c, so the
  // bounds -(b y + c) / a below are bit-identical and their spans meet without cracks
  float inverse_a[3];
  for (int i = 0; i < 3; ++i) inverse_a[i] = e[i].a != 0.0f ? 1.0f / e[i].a : 0.0f;
  const auto width = static_cast<float>(k.width);
  float* __restrict depth_row = inverse_depth_.data();
  uint32_t* __restrict color_row = color_.data();
  for (int v = row_begin; v <= row_end; ++v) {
    const float py = v + 0.5f;
    // the span of pixel centres where every edge function is >= 0, solved per edge
    int lo = col_lo;
    int hi = col_hi;
    for (int i = 0; i < 3; ++i) {
      const Edge& edge = e[i];
      const float rest = edge.b * py + edge.c;
      if (edge.a == 0.0f) {
        if (rest < 0.0f) hi = -1;
        continue;
      }
      const float bound = -rest * inverse_a[i];  // w(x) >= 0 on one side of this x
      if (edge.a > 0.0f) {
        lo = std::max(lo, static_cast<int>(std::clamp(std::ceil(bound - 0.5f), -1.0f, width)));
      } else {
        hi = std::min(hi, static_cast<int>(std::clamp(std::floor(bound - 0.5f), -1.0f, width)));
      }
    }
    if (lo > hi) continue;
    const size_t row = static_cast<size_t>(v) * k.width;
    float* __restrict z = depth_row + row;
    uint32_t* __restrict px = color_row + row;
    const float start = dz_dx * (lo + 0.5f) + dz_dy * py + dz_0;
    // branch-free so that the compiler vectorizes the z-test
    for (int u = lo; u <= hi; ++u) {
      const float inverse = start + dz_dx * static_cast<float>(u - lo);
      const bool closer = inverse > z[u];
      z[u] = closer ? inverse : z[u];
      px[u] = closer ? color : px[u];
    }
  }
}

}  // namespace asl::sim
