#include <filesystem>
#include <fstream>
#include <string>

#include <Eigen/Geometry>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "sim/mesh.h"

namespace asl::sim {
namespace {

using ::testing::HasSubstr;

// Writes `text` into a fresh file in the test's temporary folder and returns its path.
std::filesystem::path WriteTemp(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "asl_mesh_loader_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path;
}

TEST(LoadMesh, TriangulatesAnObjQuadAndAppliesTheScale) {
  const auto path = WriteTemp("quad.obj",
                              "v 0 0 0\nv 1 0 0\nv 1 2 0\nv 0 2 0\n"
                              "f 1 2 3 4\n");
  const TriangleMesh mesh = LoadMesh(path, Eigen::Vector3d(2.0, 0.5, 1.0));
  ASSERT_EQ(mesh.triangles.size(), 2u);
  Eigen::Vector3f max = Eigen::Vector3f::Constant(-1e9f);
  Eigen::Vector3f min = Eigen::Vector3f::Constant(1e9f);
  for (const auto& v : mesh.vertices) {
    max = max.cwiseMax(v);
    min = min.cwiseMin(v);
  }
  EXPECT_NEAR(max.x(), 2.0f, 1e-6f);
  EXPECT_NEAR(max.y(), 1.0f, 1e-6f);
  EXPECT_NEAR(min.x(), 0.0f, 1e-6f);
  // counter-clockwise seen from +z: every triangle's normal points up
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f n = (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                                  .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    EXPECT_GT(n.z(), 0.0f);
  }
}

TEST(LoadMesh, MirroringScaleKeepsOutwardWinding) {
  const auto path = WriteTemp("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const TriangleMesh mesh = LoadMesh(path, Eigen::Vector3d(-1.0, 1.0, 1.0));
  ASSERT_EQ(mesh.triangles.size(), 1u);
  const auto& t = mesh.triangles[0];
  const Eigen::Vector3f n =
      (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
  EXPECT_GT(n.z(), 0.0f);
}

TEST(LoadMesh, ReadsAnAsciiStl) {
  const auto path = WriteTemp("tri.stl",
                              "solid t\nfacet normal 0 0 1\nouter loop\n"
                              "vertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                              "endloop\nendfacet\nendsolid t\n");
  const TriangleMesh mesh = LoadMesh(path);
  EXPECT_EQ(mesh.triangles.size(), 1u);
  EXPECT_EQ(mesh.vertices.size(), 3u);
}

TEST(LoadMesh, MissingFileNamesIt) {
  EXPECT_THAT([] { LoadMesh("/nonexistent/chair.obj"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("/nonexistent/chair.obj")));
}

TEST(LoadMesh, UnreadableFileNamesIt) {
  const auto path = WriteTemp("garbage.obj", "this is not a mesh\n");
  EXPECT_THAT([&] { LoadMesh(path); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("garbage.obj")));
}

}  // namespace
}  // namespace asl::sim
