# World description and files.
asl_add_test(world_test
  SOURCES world_io_test.cpp
  LIBS asl::sim)

# Sensors: meshes, the rasterizer, cameras, lidar, ground truth.
asl_add_test(sensors_test
  SOURCES mesh_loader_test.cpp
  LIBS asl::sim)
