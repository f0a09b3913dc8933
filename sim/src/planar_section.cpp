#include "planar_section.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/assert.h"
#include "sim/mesh.h"

namespace asl::sim::internal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Distance from p to the segment a-b.
double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double s = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + s * ab - p).norm();
}

// Whether p is inside the closed polygon(s) formed by the segments (even-odd crossing rule on
// a ray towards +x).
bool InsideSegments(const std::vector<std::array<Eigen::Vector2d, 2>>& segments,
                    const Eigen::Vector2d& p) {
  bool inside = false;
  for (const auto& [a, b] : segments) {
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
      if (x > p.x()) inside = !inside;
    }
  }
  return inside;
}

// Whether the segment a-b meets the axis-aligned box [lo, hi] (Liang-Barsky clipping).
bool SegmentMeetsBox(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& lo,
                     const Eigen::Vector2d& hi) {
  double t0 = 0.0;
  double t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    if (std::abs(d[axis]) < 1e-15) {
      if (a[axis] < lo[axis] || a[axis] > hi[axis]) return false;
      continue;
    }
    double ta = (lo[axis] - a[axis]) / d[axis];
    double tb = (hi[axis] - a[axis]) / d[axis];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// The segments where the plane z = h cuts a mesh's triangles (mesh frame, z up).
void SliceMesh(const TriangleMesh& mesh, double h,
               std::vector<std::array<Eigen::Vector2d, 2>>& out) {
  for (const auto& t : mesh.triangles) {
    Eigen::Vector3d p[3];
    double d[3];
    for (int i = 0; i < 3; ++i) {
      p[i] = mesh.vertices[t[i]].cast<double>();
      d[i] = p[i].z() - h;
    }
    // a vertex exactly on the plane counts as below, so each crossing triangle gives exactly
    // two crossing edges and neighbours agree on the shared point
    Eigen::Vector2d points[2];
    int count = 0;
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      if ((d[i] > 0.0) != (d[j] > 0.0) && count < 2) {
        const double s = d[i] / (d[i] - d[j]);
        const Eigen::Vector3d q = p[i] + s * (p[j] - p[i]);
        points[count++] = q.head<2>();
      }
    }
    if (count == 2 && (points[0] - points[1]).squaredNorm() > 1e-18) {
      out.push_back({points[0], points[1]});
    }
  }
}

void SetBound(SectionElement& e) {
  switch (e.type) {
    case SectionElement::Type::kRect:
      e.bound_center_local = Eigen::Vector2d::Zero();
      e.bound_radius_m = e.half_extent_m.norm();
      break;
    case SectionElement::Type::kCircle:
      e.bound_center_local = Eigen::Vector2d::Zero();
      e.bound_radius_m = e.radius_m;
      break;
    case SectionElement::Type::kSegments: {
      Eigen::Vector2d lo = Eigen::Vector2d::Constant(kInf);
      Eigen::Vector2d hi = -lo;
      for (const auto& [a, b] : e.segments) {
        lo = lo.cwiseMin(a).cwiseMin(b);
        hi = hi.cwiseMax(a).cwiseMax(b);
      }
      e.bound_center_local = 0.5 * (lo + hi);
      double radius = 0.0;
      for (const auto& [a, b] : e.segments) {
        radius = std::max(
            {radius, (a - e.bound_center_local).norm(), (b - e.bound_center_local).norm()});
      }
      e.bound_radius_m = radius;
      break;
    }
  }
}

bool AnyHeightWithin(const std::vector<double>& heights, double top_m) {
  return std::any_of(heights.begin(), heights.end(),
                     [&](double h) { return h >= 0.0 && h <= top_m; });
}

}  // namespace

void SectionElement::SetPose(const Pose2& pose) {
  position_m = {pose.x, pose.y};
  cos_yaw = std::cos(pose.theta);
  sin_yaw = std::sin(pose.theta);
}

Eigen::Vector2d SectionElement::ToLocal(const Eigen::Vector2d& p_W) const {
  const Eigen::Vector2d d = p_W - position_m;
  return {cos_yaw * d.x() + sin_yaw * d.y(), -sin_yaw * d.x() + cos_yaw * d.y()};
}

Eigen::Vector2d SectionElement::DirectionToLocal(const Eigen::Vector2d& d_W) const {
  return {cos_yaw * d_W.x() + sin_yaw * d_W.y(), -sin_yaw * d_W.x() + cos_yaw * d_W.y()};
}

Eigen::Vector2d SectionElement::BoundCenterWorld() const {
  const Eigen::Vector2d& c = bound_center_local;
  return position_m +
         Eigen::Vector2d(cos_yaw * c.x() - sin_yaw * c.y(), sin_yaw * c.x() + cos_yaw * c.y());
}

double SectionElement::Intersect(const Eigen::Vector2d& origin_W,
                                 const Eigen::Vector2d& direction_W) const {
  const Eigen::Vector2d o = ToLocal(origin_W);
  const Eigen::Vector2d d = DirectionToLocal(direction_W);
  switch (type) {
    case Type::kRect: {
      // slabs
      double t_near = -kInf;
      double t_far = kInf;
      for (int axis = 0; axis < 2; ++axis) {
        const double h = half_extent_m[axis];
        if (std::abs(d[axis]) < 1e-15) {
          if (std::abs(o[axis]) > h) return kInf;
          continue;
        }
        double t0 = (-h - o[axis]) / d[axis];
        double t1 = (h - o[axis]) / d[axis];
        if (t0 > t1) std::swap(t0, t1);
        t_near = std::max(t_near, t0);
        t_far = std::min(t_far, t1);
      }
      if (t_near > t_far || t_far < 0.0) return kInf;
      return std::max(0.0, t_near);
    }
    case Type::kCircle: {
      const double b = o.dot(d);
      const double c = o.squaredNorm() - radius_m * radius_m;
      if (c <= 0.0) return 0.0;
      if (b > 0.0) return kInf;
      const double discriminant = b * b - c;
      if (discriminant < 0.0) return kInf;
      return -b - std::sqrt(discriminant);
    }
    case Type::kSegments: {
      double best = kInf;
      for (const auto& [a, b] : segments) {
        const Eigen::Vector2d e = b - a;
        const double denominator = Cross(d, e);
        if (std::abs(denominator) < 1e-15) continue;
        const Eigen::Vector2d w = a - o;
        const double t = Cross(w, e) / denominator;
        const double s = Cross(w, d) / denominator;
        if (t >= 0.0 && s >= 0.0 && s <= 1.0) best = std::min(best, t);
      }
      return best;
    }
  }
  return kInf;
}

double SectionElement::Distance(const Eigen::Vector2d& p_W) const {
  const Eigen::Vector2d p = ToLocal(p_W);
  switch (type) {
    case Type::kRect: {
      const Eigen::Vector2d q = p.cwiseAbs() - half_extent_m;
      return q.cwiseMax(0.0).norm();
    }
    case Type::kCircle:
      return std::max(0.0, p.norm() - radius_m);
    case Type::kSegments: {
      if (InsideSegments(segments, p)) return 0.0;
      double best = kInf;
      for (const auto& [a, b] : segments) best = std::min(best, SegmentDistance(p, a, b));
      return best;
    }
  }
  return kInf;
}

bool SectionElement::OverlapsSquare(const Eigen::Vector2d& center_W, double half_m) const {
  switch (type) {
    case Type::kRect: {
      // separating axes: the world's x and y, the rectangle's local x and y
      const Eigen::Vector2d delta = position_m - center_W;
      const double c = std::abs(cos_yaw);
      const double s = std::abs(sin_yaw);
      const Eigen::Vector2d& h = half_extent_m;
      // shapes that only touch (a wall face on a cell boundary) do not overlap
      constexpr double kTouch = 1e-9;
      if (std::abs(delta.x()) >= half_m + h.x() * c + h.y() * s - kTouch) return false;
      if (std::abs(delta.y()) >= half_m + h.x() * s + h.y() * c - kTouch) return false;
      const Eigen::Vector2d local = DirectionToLocal(delta);
      const double square_extent = half_m * (c + s);
      if (std::abs(local.x()) >= h.x() + square_extent - kTouch) return false;
      if (std::abs(local.y()) >= h.y() + square_extent - kTouch) return false;
      return true;
    }
    case Type::kCircle: {
      const Eigen::Vector2d d = position_m - center_W;
      const Eigen::Vector2d nearest = d.cwiseMax(-half_m).cwiseMin(half_m);
      return (d - nearest).norm() < radius_m - 1e-9;
    }
    case Type::kSegments: {
      // in the local frame the square is a rotated square: test its centre inside the slice,
      // then every segment against the square in world coordinates
      if (InsideSegments(segments, ToLocal(center_W))) return true;
      const Eigen::Vector2d lo = center_W.array() - half_m;
      const Eigen::Vector2d hi = center_W.array() + half_m;
      for (const auto& [a, b] : segments) {
        const Eigen::Vector2d a_W = position_m + Eigen::Vector2d(cos_yaw * a.x() - sin_yaw * a.y(),
                                                                 sin_yaw * a.x() + cos_yaw * a.y());
        const Eigen::Vector2d b_W = position_m + Eigen::Vector2d(cos_yaw * b.x() - sin_yaw * b.y(),
                                                                 sin_yaw * b.x() + cos_yaw * b.y());
        if (SegmentMeetsBox(a_W, b_W, lo, hi)) return true;
      }
      return false;
    }
  }
  return false;
}

void PlanarSection::SetObstaclePoses(std::span<const Pose2> poses) {
  ASL_DEMAND(poses.size() == obstacle_element.size());
  for (size_t i = 0; i < poses.size(); ++i) {
    if (obstacle_element[i] >= 0) elements[obstacle_element[i]].SetPose(poses[i]);
  }
}

double PlanarSection::CastRay(const Eigen::Vector2d& origin_W, const Eigen::Vector2d& direction_W,
                              double max_range_m) const {
  double best = max_range_m;
  bool hit = false;
  for (const SectionElement& e : elements) {
    // bounding-circle rejection: behind, beside, or beyond the best hit so far
    const Eigen::Vector2d to_center = e.BoundCenterWorld() - origin_W;
    const double along = to_center.dot(direction_W);
    const double radius = e.bound_radius_m;
    if (along + radius < 0.0 || along - radius > best) continue;
    const double across = Cross(direction_W, to_center);
    if (across * across > radius * radius + 1e-12) continue;
    const double t = e.Intersect(origin_W, direction_W);
    if (t <= best) {
      best = t;
      hit = true;
    }
  }
  return hit ? best : kInf;
}

double PlanarSection::Distance(const Eigen::Vector2d& p_W) const {
  double best = kInf;
  for (const SectionElement& e : elements) {
    const double lower = (e.BoundCenterWorld() - p_W).norm() - e.bound_radius_m;
    if (lower >= best) continue;
    best = std::min(best, e.Distance(p_W));
  }
  return best;
}

PlanarSection BuildSection(const WorldSpec& world, const SectionOptions& options) {
  PlanarSection section;
  for (const Wall& wall : world.walls) {
    if (!AnyHeightWithin(options.heights_m, wall.height_m)) continue;
    const Eigen::Vector2d d = wall.end_m - wall.start_m;
    const Eigen::Vector2d mid = 0.5 * (wall.start_m + wall.end_m);
    // half a thickness beyond each end, as the simulator's and the renderer's walls
    SectionElement e;
    e.type = SectionElement::Type::kRect;
    e.half_extent_m = {0.5 * (d.norm() + wall.thickness_m), 0.5 * wall.thickness_m};
    e.SetPose({mid.x(), mid.y(), std::atan2(d.y(), d.x())});
    SetBound(e);
    section.elements.push_back(std::move(e));
  }
  for (size_t i = 0; i < world.obstacles.size(); ++i) {
    const Obstacle& obstacle = world.obstacles[i];
    const Shape& shape = obstacle.shape;
    section.obstacle_element.push_back(-1);
    if (obstacle.motion && !options.include_moving_obstacles) continue;
    SectionElement e;
    e.obstacle_index = static_cast<int>(i);
    switch (shape.type) {
      case ShapeType::kBox:
        if (!AnyHeightWithin(options.heights_m, shape.box_size_m.z())) continue;
        e.type = SectionElement::Type::kRect;
        e.half_extent_m = 0.5 * shape.box_size_m.head<2>();
        break;
      case ShapeType::kCylinder:
        if (!AnyHeightWithin(options.heights_m, shape.height_m)) continue;
        e.type = SectionElement::Type::kCircle;
        e.radius_m = shape.radius_m;
        break;
      case ShapeType::kMesh: {
        e.type = SectionElement::Type::kSegments;
        const TriangleMesh mesh =
            LoadMesh(ResolveAssetPath(world, shape.mesh_path), shape.mesh_scale);
        for (double h : options.heights_m) SliceMesh(mesh, h, e.segments);
        if (e.segments.empty()) continue;
        break;
      }
    }
    e.SetPose(ObstaclePoseAt(obstacle, 0.0));
    SetBound(e);
    section.obstacle_element.back() = static_cast<int>(section.elements.size());
    section.elements.push_back(std::move(e));
  }
  return section;
}

}  // namespace asl::sim::internal
