# asl::sim: Qt-free. World description, Bullet physics, the Turtlebot2 from URDF, sensors.
# Bullet, urdfdom and Assimp types never leave sim/src.
find_package(Bullet REQUIRED)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)

# World description and files.
set(ASL_SIM_WORLD_SOURCES
  src/world_spec.cpp
  src/world_io.cpp
)

# Robot model (URDF), physics and the simulator.
set(ASL_SIM_PHYSICS_SOURCES
  src/robot_model.cpp
  src/bullet_builder.cpp
  src/simulator.cpp
)

# Meshes, the rasterizer, cameras, lidar and ground truth.
set(ASL_SIM_SENSOR_SOURCES
  src/mesh_loader.cpp
  src/render_scene.cpp
  src/rasterizer.cpp
  src/camera.cpp
  src/planar_section.cpp
  src/lidar.cpp
  src/ground_truth.cpp
  src/image_io.cpp
)

add_library(sim STATIC ${ASL_SIM_WORLD_SOURCES} ${ASL_SIM_PHYSICS_SOURCES} ${ASL_SIM_SENSOR_SOURCES})
add_library(asl::sim ALIAS sim)
target_include_directories(sim PUBLIC include PRIVATE src "${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR}")
target_compile_features(sim PUBLIC cxx_std_20)
target_compile_definitions(sim PRIVATE ASL_SOURCE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(sim
  PUBLIC asl::common Eigen3::Eigen
  PRIVATE ${BULLET_LIBRARIES} urdfdom::urdfdom_model assimp::assimp PNG::PNG ZLIB::ZLIB)
asl_set_warnings(sim)
