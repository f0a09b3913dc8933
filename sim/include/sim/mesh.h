#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include <Eigen/Core>

namespace asl::sim {

/// An indexed triangle mesh in its own frame (m). Counter-clockwise winding seen from outside.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;           ///< (num_vertices)
  std::vector<std::array<uint32_t, 3>> triangles;  ///< indices into vertices, (num_triangles)
};

/// Loads every mesh of a file through Assimp (OBJ, STL, DAE, PLY...), triangulated, node
/// transforms applied, each vertex scaled per axis by `scale`.
/// @throws InputError naming the file when it is missing, unreadable or has no triangles.
TriangleMesh LoadMesh(const std::filesystem::path& path,
                      const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

}  // namespace asl::sim
