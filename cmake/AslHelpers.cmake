# Shared build helpers. Everything here is target-scoped: no global flags.

# Warnings (and sanitizers, when ASL_SANITIZE is set) for one of our own targets.
function(asl_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow=local
                                           -Wno-sign-compare -Wnon-virtual-dtor)
  if(ASL_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# Sanitizers are applied to every target in the tree by the presets through
# CMAKE_CXX_FLAGS_INIT-like cache entries; see CMakePresets.json ("asan", "tsan").
if(ASL_SANITIZE)
  string(REPLACE ";" "," _asl_san "${ASL_SANITIZE}")
  add_compile_options(-fsanitize=${_asl_san} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${_asl_san})
endif()

# Project-wide test data location: the shared datasets live beside the checkout.
set(ASL_SHARED_DATASETS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/datasets"
    CACHE PATH "Folder of the shared real-robot datasets (carmen/ ...); tests skip when absent")

# asl_add_test(<name> SOURCES <files...> LIBS <targets...> [LABELS <labels...>])
# One GoogleTest executable; its tests are discovered into ctest.
function(asl_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    ASL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ASL_SHARED_DATASETS_DIR="${ASL_SHARED_DATASETS_DIR}")
  asl_set_warnings(${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  # instrumented builds (ASL_SANITIZE, scripts/sanitize.sh) run 5-20x slower
  if(ASL_SANITIZE)
    math(EXPR ARG_TIMEOUT "${ARG_TIMEOUT} * 3")
  endif()
  set(properties TIMEOUT ${ARG_TIMEOUT} ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  if(ARG_LABELS)
    list(APPEND properties LABELS "${ARG_LABELS}")
  endif()
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60
    PROPERTIES ${properties})
endfunction()
