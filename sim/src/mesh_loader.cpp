#include <algorithm>
#include <cctype>
#include <string>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "common/error.h"
#include "sim/mesh.h"

namespace asl::sim {
namespace {

// Appends the triangles of `node` and its children; `transform` maps the node's coordinates
// (its own mTransformation already applied) to the mesh frame before the per-axis scale.
void AppendNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& transform,
                const Eigen::Vector3f& scale, TriangleMesh& out) {
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const auto base = static_cast<uint32_t>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out.vertices.emplace_back(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      // Points and lines survive aiProcess_Triangulate; they have no area to draw.
      if (face.mNumIndices != 3) continue;
      out.triangles.push_back(
          {base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    const aiNode& child = *node.mChildren[c];
    AppendNode(scene, child, transform * child.mTransformation, scale, out);
  }
}

}  // namespace

TriangleMesh LoadMesh(const std::filesystem::path& path, const Eigen::Vector3d& scale) {
  const std::string name = path.string();
  ThrowUnless(std::filesystem::is_regular_file(path),
              name +
                  ": mesh file does not exist (check the mesh path; relative paths are "
                  "resolved against the folder of the world or URDF file)");
  ThrowUnless(scale.allFinite() && (scale.array() != 0.0).all(),
              name + ": mesh scale must be finite and non-zero on every axis");

  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      name, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  ThrowUnless(scene != nullptr && scene->mRootNode != nullptr,
              name + ": cannot read mesh (" + importer.GetErrorString() +
                  "); use a format Assimp reads, such as OBJ, STL, PLY or DAE");

  // Collada files carry <up_axis> and <unit>, which Assimp turns into a root-node rotation and
  // scale. ROS tools (rviz, geometric_shapes) ignore that root transform, and URDFs are written
  // against them, so for .dae files we drop it too: vertices keep the file's own axes and
  // units, and the URDF's <mesh scale> sets the size.
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const aiNode& root = *scene->mRootNode;
  const aiMatrix4x4 root_transform = extension == ".dae" ? aiMatrix4x4() : root.mTransformation;

  TriangleMesh mesh;
  AppendNode(*scene, root, root_transform, scale.cast<float>(), mesh);
  ThrowUnless(!mesh.triangles.empty(),
              name + ": mesh has no triangles (points and lines are not drawn or collided)");

  // A mirroring scale (an odd number of negative axes) turns the winding inside out; flip it
  // back so that triangles stay counter-clockwise seen from outside.
  const int negative_axes = (scale.x() < 0) + (scale.y() < 0) + (scale.z() < 0);
  if (negative_axes % 2 == 1) {
    for (auto& triangle : mesh.triangles) std::swap(triangle[1], triangle[2]);
  }
  return mesh;
}

}  // namespace asl::sim
