# World description and files.
asl_add_test(world_test
  SOURCES world_io_test.cpp
  LIBS asl::sim)

# Sensors: meshes, the rasterizer, cameras, lidar, ground truth.
# The tests compare against Bullet rays (tests/sim/bullet_reference.h), so they link Bullet.
find_package(Bullet REQUIRED)
asl_add_test(sensors_test
  SOURCES mesh_loader_test.cpp camera_test.cpp lidar_test.cpp ground_truth_test.cpp
          image_io_test.cpp
  LIBS asl::sim ${BULLET_LIBRARIES})
target_include_directories(sensors_test PRIVATE "${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR}")
# Designated initialisers leave defaulted members out on purpose.
target_compile_options(sensors_test PRIVATE -Wno-missing-field-initializers)
# GCC 12 warns that the std::string a designated initialiser leaves defaulted (Shape::mesh_path)
# "may be used uninitialized" once the Obstacle is inlined into a test: a false positive, the
# member is default-constructed.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(sensors_test PRIVATE -Wno-maybe-uninitialized)
endif()

# Physics: the Turtlebot2 URDF, the Bullet builder, the simulator.
asl_add_test(sim_test
  SOURCES robot_model_test.cpp simulator_test.cpp
  LIBS asl::sim Threads::Threads)
