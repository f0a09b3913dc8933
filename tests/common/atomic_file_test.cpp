#include "common/atomic_file.h"

#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"

namespace asl {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(AtomicFileTest, WritesAndReplacesWithoutLeavingTemporaries) {
  const auto folder = std::filesystem::temp_directory_path() / "asl_atomic_file_test";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  const auto path = folder / "data.txt";
  WriteFileAtomically(path, "first");
  WriteFileAtomically(path, "second, longer");
  EXPECT_EQ(ReadFile(path), "second, longer");
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder)) ++files;
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(folder);
}

TEST(AtomicFileTest, MissingFolderIsAnInputError) {
  EXPECT_THAT([] { WriteFileAtomically("/nonexistent_folder_asl/x.txt", "x"); },
              ThrowsMessage<InputError>(HasSubstr("does not exist")));
  EXPECT_THAT([] { ReadFile("/nonexistent_folder_asl/x.txt"); },
              ThrowsMessage<InputError>(HasSubstr("no such file")));
}

}  // namespace
}  // namespace asl
