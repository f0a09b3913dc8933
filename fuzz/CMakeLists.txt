# libFuzzer targets, one per reader of outside data (see fuzz/README.md). Built only with
# -DASL_BUILD_FUZZ=ON and clang (the "fuzz" preset); CI replays the corpus in
# tests/fuzz_corpus/ through the same asl::fuzz functions in the normal build instead.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "ASL_BUILD_FUZZ needs clang (libFuzzer): use the 'fuzz' preset")
endif()

# The torch-free checkpoint reader of rl/, so the fuzz build needs no libtorch.
add_library(asl_fuzz_checkpoint STATIC
  ${PROJECT_SOURCE_DIR}/rl/src/checkpoint.cpp
  ${PROJECT_SOURCE_DIR}/rl/src/options.cpp
)
target_include_directories(asl_fuzz_checkpoint PUBLIC ${PROJECT_SOURCE_DIR}/rl/include)
target_compile_features(asl_fuzz_checkpoint PUBLIC cxx_std_20)
target_link_libraries(asl_fuzz_checkpoint PUBLIC asl::common nlohmann_json::nlohmann_json
                                          PRIVATE ZLIB::ZLIB)

# asl_add_fuzzer(<name> ENTRY <asl::fuzz function> SOURCES <files...> LIBS <targets...>)
function(asl_add_fuzzer name)
  cmake_parse_arguments(ARG "" "ENTRY" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} fuzz_main.cpp ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE ASL_FUZZ_ENTRY=${ARG_ENTRY})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  asl_set_warnings(${name})
endfunction()

asl_add_fuzzer(world_fuzz ENTRY FuzzWorld SOURCES inputs_world.cpp LIBS asl::sim)
asl_add_fuzzer(urdf_fuzz ENTRY FuzzUrdf SOURCES inputs_urdf.cpp LIBS asl::sim)
asl_add_fuzzer(carmen_fuzz ENTRY FuzzCarmen SOURCES inputs_carmen.cpp LIBS asl::mapping)
asl_add_fuzzer(pgm_yaml_fuzz ENTRY FuzzPgmYaml SOURCES inputs_pgm_yaml.cpp LIBS asl::mapping)
asl_add_fuzzer(checkpoint_fuzz ENTRY FuzzCheckpoint SOURCES inputs_checkpoint.cpp
               LIBS asl_fuzz_checkpoint ZLIB::ZLIB)
