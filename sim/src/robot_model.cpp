#include "sim/robot_model.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>
#include <system_error>

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include "common/assert.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "sim/mesh.h"

namespace asl::sim {
namespace {

Eigen::Isometry3d ToIsometry3(const urdf::Pose& pose) {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  transform.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return transform;
}

// A mesh's file name as written in the URDF, resolved: `package://<pkg>/<rest>` and relative
// names against the URDF's folder, `file://<abs>` and absolute names as they are.
std::filesystem::path ResolveMeshPath(const std::string& filename,
                                      const std::filesystem::path& urdf_dir) {
  constexpr std::string_view kPackage = "package://";
  constexpr std::string_view kFile = "file://";
  if (filename.rfind(kPackage, 0) == 0) {
    const std::string rest = filename.substr(kPackage.size());
    const size_t slash = rest.find('/');
    return urdf_dir / (slash == std::string::npos ? rest : rest.substr(slash + 1));
  }
  if (filename.rfind(kFile, 0) == 0) return std::filesystem::path(filename.substr(kFile.size()));
  const std::filesystem::path path(filename);
  return path.is_absolute() ? path : urdf_dir / path;
}

LinkGeometry ConvertGeometry(const urdf::Geometry& geometry, const urdf::Pose& origin,
                             const std::filesystem::path& urdf_path, const std::string& where) {
  LinkGeometry out;
  out.X_LG = ToIsometry3(origin);
  switch (geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(geometry);
      out.type = LinkGeometry::Type::kBox;
      out.box_size_m = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      ThrowUnless(out.box_size_m.minCoeff() > 0.0,
                  urdf_path.string() + ": " + where + ": box size must be > 0 in x, y and z");
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
      out.type = LinkGeometry::Type::kCylinder;
      out.radius_m = cylinder.radius;
      out.length_m = cylinder.length;
      ThrowUnless(out.radius_m > 0.0 && out.length_m > 0.0,
                  urdf_path.string() + ": " + where + ": cylinder radius and length must be > 0");
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const urdf::Sphere&>(geometry);
      out.type = LinkGeometry::Type::kSphere;
      out.radius_m = sphere.radius;
      ThrowUnless(out.radius_m > 0.0,
                  urdf_path.string() + ": " + where + ": sphere radius must be > 0");
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(geometry);
      out.type = LinkGeometry::Type::kMesh;
      out.mesh_path = ResolveMeshPath(mesh.filename, urdf_path.parent_path());
      out.mesh_scale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      std::error_code error;
      ThrowUnless(std::filesystem::is_regular_file(out.mesh_path, error),
                  urdf_path.string() + ": " + where + ": mesh '" + mesh.filename +
                      "' not found (looked for " + out.mesh_path.string() +
                      "; mesh names are relative to the URDF's folder or package://<pkg>/...)");
      break;
    }
  }
  return out;
}

// Largest horizontal distance from the root's z axis of a collision geometry posed by X_RG.
double HorizontalExtent(const LinkGeometry& geometry, const Eigen::Isometry3d& X_RG) {
  auto radial = [](const Eigen::Vector3d& p) { return std::hypot(p.x(), p.y()); };
  double extent = 0.0;
  switch (geometry.type) {
    case LinkGeometry::Type::kSphere:
      extent = radial(X_RG.translation()) + geometry.radius_m;
      break;
    case LinkGeometry::Type::kBox:
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d local(((corner & 1) ? 0.5 : -0.5) * geometry.box_size_m.x(),
                                    ((corner & 2) ? 0.5 : -0.5) * geometry.box_size_m.y(),
                                    ((corner & 4) ? 0.5 : -0.5) * geometry.box_size_m.z());
        extent = std::max(extent, radial(X_RG * local));
      }
      break;
    case LinkGeometry::Type::kCylinder: {
      // The rims, sampled on the circumscribed polygon, so the figure never underestimates.
      constexpr int kSamples = 128;
      const double radius = geometry.radius_m / std::cos(M_PI / kSamples);
      for (int i = 0; i < kSamples; ++i) {
        const double angle = 2.0 * M_PI * i / kSamples;
        for (double z : {-0.5 * geometry.length_m, 0.5 * geometry.length_m}) {
          extent = std::max(extent, radial(X_RG * Eigen::Vector3d(radius * std::cos(angle),
                                                                  radius * std::sin(angle), z)));
        }
      }
      break;
    }
    case LinkGeometry::Type::kMesh: {
      const TriangleMesh mesh = LoadMesh(geometry.mesh_path, geometry.mesh_scale);
      for (const Eigen::Vector3f& v : mesh.vertices) {
        extent = std::max(extent, radial(X_RG * v.cast<double>()));
      }
      break;
    }
  }
  return extent;
}

}  // namespace

int RobotModel::FindLink(const std::string& link_name) const {
  for (size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == link_name) return static_cast<int>(i);
  }
  return -1;
}

Eigen::Isometry3d RobotModel::LinkPoseInRoot(const std::string& link_name) const {
  ThrowUnless(FindLink(link_name) >= 0,
              "robot '" + name + "': no link named '" + link_name + "' in its URDF");
  Eigen::Isometry3d X_RL = Eigen::Isometry3d::Identity();
  std::string current = link_name;
  // Walk up to the root; a URDF is a tree, so this ends after at most links.size() joints.
  for (size_t depth = 0; current != root_link; ++depth) {
    ASL_DEMAND(depth <= joints.size());
    const auto joint = std::find_if(joints.begin(), joints.end(),
                                    [&](const RobotJoint& j) { return j.child_link == current; });
    ASL_DEMAND(joint != joints.end());
    X_RL = joint->X_PC * X_RL;
    current = joint->parent_link;
  }
  return X_RL;
}

double RobotModel::TotalMass() const {
  double mass_kg = 0.0;
  for (const RobotLink& link : links) mass_kg += link.mass_kg;
  return mass_kg;
}

RobotModel LoadRobotModel(const std::filesystem::path& urdf_path, const RobotFrameNames& names) {
  const std::string file = urdf_path.string();
  const std::string text = ReadFile(urdf_path);
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(text);
  ThrowUnless(urdf != nullptr,
              file +
                  ": not a valid URDF (urdfdom rejected it and printed its reason above: "
                  "check the <robot> element, that every joint names existing parent and "
                  "child links, and that numbers are well formed)");
  ThrowUnless(urdf->getRoot() != nullptr, file + ": the URDF has no root link");

  RobotModel model;
  model.name = urdf->getName();
  model.root_link = urdf->getRoot()->name;

  // Links depth-first from the root (children in urdfdom's order), each joint before its child.
  std::function<void(const urdf::Link&)> add_link = [&](const urdf::Link& link) {
    RobotLink out;
    out.name = link.name;
    if (link.inertial) {
      const urdf::Inertial& inertial = *link.inertial;
      out.mass_kg = inertial.mass;
      out.X_LI = ToIsometry3(inertial.origin);
      out.inertia_kgm2 << inertial.ixx, inertial.ixy, inertial.ixz, inertial.ixy, inertial.iyy,
          inertial.iyz, inertial.ixz, inertial.iyz, inertial.izz;
      ThrowUnless(out.mass_kg >= 0.0 && std::isfinite(out.mass_kg),
                  file + ": link '" + link.name + "': <mass> must be >= 0");
      ThrowUnless(out.mass_kg == 0.0 || out.inertia_kgm2.diagonal().minCoeff() > 0.0,
                  file + ": link '" + link.name +
                      "': <inertia> ixx, iyy and izz must be > 0 for a link with mass");
    }
    for (size_t i = 0; i < link.visual_array.size(); ++i) {
      const urdf::Visual& visual = *link.visual_array[i];
      ThrowUnless(visual.geometry != nullptr,
                  file + ": link '" + link.name + "': <visual> without <geometry>");
      LinkGeometry geometry =
          ConvertGeometry(*visual.geometry, visual.origin, urdf_path,
                          "link '" + link.name + "' visual " + std::to_string(i));
      if (visual.material) {
        geometry.color = {visual.material->color.r, visual.material->color.g,
                          visual.material->color.b};
      }
      out.visuals.push_back(std::move(geometry));
    }
    for (size_t i = 0; i < link.collision_array.size(); ++i) {
      const urdf::Collision& collision = *link.collision_array[i];
      ThrowUnless(collision.geometry != nullptr,
                  file + ": link '" + link.name + "': <collision> without <geometry>");
      out.collisions.push_back(
          ConvertGeometry(*collision.geometry, collision.origin, urdf_path,
                          "link '" + link.name + "' collision " + std::to_string(i)));
    }
    model.links.push_back(std::move(out));
    for (const urdf::JointSharedPtr& joint : link.child_joints) {
      RobotJoint j;
      j.name = joint->name;
      j.parent_link = joint->parent_link_name;
      j.child_link = joint->child_link_name;
      j.X_PC = ToIsometry3(joint->parent_to_joint_origin_transform);
      j.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z);
      switch (joint->type) {
        case urdf::Joint::FIXED:
          j.type = RobotJoint::Type::kFixed;
          break;
        case urdf::Joint::CONTINUOUS:
          j.type = RobotJoint::Type::kContinuous;
          break;
        case urdf::Joint::REVOLUTE:
          j.type = RobotJoint::Type::kRevolute;
          break;
        default:
          throw InputError(file + ": joint '" + joint->name +
                           "': only fixed, continuous and revolute joints are supported");
      }
      if (j.type != RobotJoint::Type::kFixed) {
        ThrowUnless(j.axis.norm() > 0.0, file + ": joint '" + j.name + "': <axis> is zero");
        j.axis.normalize();
      }
      model.joints.push_back(std::move(j));
    }
    for (const urdf::LinkSharedPtr& child : link.child_links) add_link(*child);
  };
  add_link(*urdf->getRoot());

  // Drive geometry from the wheel joints.
  std::vector<Eigen::Vector3d> wheel_centres;
  for (const std::string& joint_name : {names.left_wheel_joint, names.right_wheel_joint}) {
    const auto joint = std::find_if(model.joints.begin(), model.joints.end(),
                                    [&](const RobotJoint& j) { return j.name == joint_name; });
    ThrowUnless(joint != model.joints.end(),
                file + ": no joint named '" + joint_name +
                    "' (the simulator drives the wheels through it; add a continuous joint of "
                    "that name or set RobotFrameNames)");
    ThrowUnless(joint->type != RobotJoint::Type::kFixed,
                file + ": joint '" + joint_name + "' must be continuous or revolute");
    const RobotLink& wheel = model.links[model.FindLink(joint->child_link)];
    ThrowUnless(!wheel.collisions.empty() &&
                    (wheel.collisions.front().type == LinkGeometry::Type::kCylinder ||
                     wheel.collisions.front().type == LinkGeometry::Type::kSphere),
                file + ": link '" + wheel.name +
                    "': a wheel needs a <collision> cylinder (or sphere) giving its radius");
    ThrowUnless(wheel.mass_kg > 0.0, file + ": link '" + wheel.name + "': a wheel needs a mass");
    model.wheel_radius_m = wheel.collisions.front().radius_m;
    wheel_centres.push_back(model.LinkPoseInRoot(wheel.name).translation());
  }
  model.wheel_separation_m = (wheel_centres[0] - wheel_centres[1]).norm();
  ThrowUnless(model.wheel_separation_m > 0.0, file + ": the two wheels are at the same place");

  for (const std::string& frame : {names.camera_link, names.lidar_link}) {
    ThrowUnless(model.FindLink(frame) >= 0,
                file + ": no link named '" + frame + "' (the sensors are mounted on it)");
  }

  model.footprint_radius_m = 0.0;
  for (const RobotLink& link : model.links) {
    const Eigen::Isometry3d X_RL = model.LinkPoseInRoot(link.name);
    for (const LinkGeometry& geometry : link.collisions) {
      model.footprint_radius_m =
          std::max(model.footprint_radius_m, HorizontalExtent(geometry, X_RL * geometry.X_LG));
    }
  }
  ThrowUnless(model.footprint_radius_m > 0.0, file + ": the robot has no <collision> geometry");
  ThrowUnless(model.TotalMass() > 0.0, file + ": the robot has no mass");
  return model;
}

std::filesystem::path DefaultAssetsDir() {
  std::error_code error;
  if (const char* env = std::getenv("ASL_ASSETS_DIR"); env != nullptr && *env != '\0') {
    ThrowUnless(std::filesystem::is_directory(env, error),
                std::string("ASL_ASSETS_DIR=") + env +
                    " is not a folder (point it at the assets/ folder, or unset it)");
    return std::filesystem::path(env);
  }
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    for (const char* relative : {"../share/asl/assets", "../assets"}) {
      const std::filesystem::path candidate = exe.parent_path() / relative;
      if (std::filesystem::is_directory(candidate / "robots", error)) {
        return candidate.lexically_normal();
      }
    }
  }
  const std::filesystem::path source(ASL_SOURCE_ASSETS_DIR);
  ThrowUnless(std::filesystem::is_directory(source, error),
              "no assets folder found (looked beside the executable and in " + source.string() +
                  "); set ASL_ASSETS_DIR to the assets/ folder");
  return source;
}

std::filesystem::path DefaultTurtlebotUrdf() {
  return DefaultAssetsDir() / "robots" / "turtlebot2" / "turtlebot2.urdf";
}

}  // namespace asl::sim
