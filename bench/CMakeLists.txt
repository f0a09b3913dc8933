# Google Benchmark micro-benchmarks. End-to-end benchmarks are `asl bench ...` commands.
foreach(suite sim mapping rl)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt")
    if(suite STREQUAL "rl" AND NOT ASL_BUILD_RL)
      continue()
    endif()
    add_subdirectory(${suite})
  endif()
endforeach()
