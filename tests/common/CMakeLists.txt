asl_add_test(common_test
  SOURCES json_reader_test.cpp atomic_file_test.cpp
  LIBS asl::common)
