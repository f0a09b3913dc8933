# asl::common: the few pieces every library shares (assertions, input errors, atomic files,
# a JSON reader that rejects unknown keys). Qt-free, and free of sim/mapping/rl.
add_library(common STATIC
  src/assert.cpp
  src/atomic_file.cpp
  src/json_reader.cpp
)
add_library(asl::common ALIAS common)
target_include_directories(common PUBLIC include PRIVATE src)
target_compile_features(common PUBLIC cxx_std_20)
target_link_libraries(common PUBLIC nlohmann_json::nlohmann_json)
if(ASL_ENABLE_ASSERT)
  target_compile_definitions(common PUBLIC ASL_ENABLE_ASSERT=1)
endif()
asl_set_warnings(common)
