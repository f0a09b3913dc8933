# Qt Test suites for app/: the editor's document and commands, the scene driven by real mouse
# events, and the main window. They run offscreen (no display needed).
function(asl_add_qt_test name)
  add_executable(${name} ${name}.cpp test_support.h)
  target_link_libraries(${name} PRIVATE asl::gui Qt6::Test)
  target_compile_definitions(${name} PRIVATE ASL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  asl_set_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  # instrumented builds (ASL_SANITIZE, scripts/sanitize.sh) run these 5-20x slower
  set(timeout 120)
  if(ASL_SANITIZE)
    set(timeout 900)
  endif()
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    TIMEOUT ${timeout}
    LABELS app)
endfunction()

asl_add_qt_test(world_document_test)
asl_add_qt_test(world_editor_test)
asl_add_qt_test(main_window_test)
if(TARGET asl::app_core)
  asl_add_qt_test(live_session_test)
  asl_add_qt_test(train_test)
  # five tiny training runs (seconds each; a loaded machine needs more than the default)
  asl_add_qt_test(train_actions_test)
  if(NOT ASL_SANITIZE)
    set_tests_properties(train_actions_test PROPERTIES TIMEOUT 300)
  endif()
endif()

# app/core (no Qt): the Active SLAM session and map scoring, as GoogleTest.
if(ASL_BUILD_RL)
  asl_add_test(app_core_test
    SOURCES map_scoring_test.cpp active_slam_session_test.cpp
    LIBS asl::app_core)
endif()
