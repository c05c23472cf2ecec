#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <functional>
#include <string>

#include "md/io/file_guard.hpp"
#include "md/io/h5.hpp"
#include "tests/md/io/scratch_dir.hpp"

namespace haff::md::io {
namespace {

using test::ScratchDir;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(CheckFilePath, RefusesWhatIsNotAFile) {
  ScratchDir dir;
  std::filesystem::create_directories(dir / "existing");
  EXPECT_NE(error_of([&] { check_file_path("", "output.path"); }).find("output.path is empty"), std::string::npos);
  EXPECT_NE(error_of([&] { check_file_path((dir / "sub").string() + "/", "output.path"); }).find("names a directory"),
            std::string::npos);
  EXPECT_NE(error_of([&] { check_file_path(dir / "existing", "output.path"); }).find("is a directory"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              check_file_path("/proc/haff-no-such.h5", "checkpoint.path");
            }).find("checkpoint.path = \"/proc/haff-no-such.h5\": cannot create a file in /proc"),
            std::string::npos);
}

TEST(CheckFilePath, CreatesMissingDirectoriesAndLeavesNoProbe) {
  ScratchDir dir;
  check_file_path(dir / "a/b/run.h5", "output.path");
  EXPECT_TRUE(std::filesystem::is_directory(dir / "a/b"));
  EXPECT_TRUE(std::filesystem::is_empty(dir / "a/b"));
}

TEST(FileLock, ASecondHolderIsRefusedUntilTheFirstReleases) {
  ScratchDir dir;
  {
    FileLock first(dir / "run.h5", "output.path");
    EXPECT_EQ(first.lock_file(), dir / ".run.h5.lock");
    const std::string message = error_of([&] { FileLock second(dir / "run.h5", "output.path"); });
    EXPECT_NE(message.find("in use by another haff run (process " + std::to_string(::getpid())), std::string::npos)
        << message;
    FileLock other(dir / "other.h5", "output.path");  // another path is free
  }
  EXPECT_TRUE(dir.listing().empty()) << "the lock files are removed on release";
  FileLock again(dir / "run.h5", "output.path");
}

TEST(RemoveStrayPartials, RemovesOnlyThePathsOwnTemporaries) {
  ScratchDir dir;
  for (const char* name : {".run.h5.partial-1-0", ".run.h5.partial-22-3", ".run.h5.checkpoint.partial-1-0",
                           ".other.h5.partial-1-0", "run.kept-1.h5", "run.h5"})
    std::ofstream(dir / name) << "x";
  EXPECT_EQ(remove_stray_partials(dir / "run.h5").size(), 2u);
  EXPECT_EQ(remove_stray_partials(dir / "run.h5.checkpoint").size(), 1u);
  EXPECT_EQ(dir.listing(), (std::vector<std::string>{".other.h5.partial-1-0", "run.h5", "run.kept-1.h5"}));
}

}  // namespace
}  // namespace haff::md::io
