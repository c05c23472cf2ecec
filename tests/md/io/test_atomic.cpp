#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <sstream>

#include "md/io/atomic_file.hpp"
#include "md/io/h5.hpp"
#include "tests/md/io/scratch_dir.hpp"

namespace haff::md::io {
namespace {

using test::ScratchDir;

std::string contents(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(AtomicOutput, CommitRenamesTheCompleteFileIntoPlace) {
  ScratchDir dir;
  AtomicOutput out(dir / "sub/run.h5", AtomicOutput::IfExists::refuse);
  EXPECT_EQ(out.temporary().parent_path(), dir / "sub");  // same directory: rename is atomic
  {
    auto f = h5::File::create(out.temporary());
    f.root().write_scalar<double>("x", 1.0);
    f.close();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "sub/run.h5")) << "no file at the final name before commit";
  out.commit();
  EXPECT_TRUE(out.committed());
  EXPECT_TRUE(std::filesystem::exists(dir / "sub/run.h5"));
  EXPECT_FALSE(std::filesystem::exists(out.temporary()));
}

TEST(AtomicOutput, FailureBeforeCommitLeavesNothingBehind) {
  ScratchDir dir;
  try {
    AtomicOutput out(dir / "run.h5", AtomicOutput::IfExists::refuse);
    auto f = h5::File::create(out.temporary());
    f.root().write_scalar<double>("x", 1.0);
    throw std::runtime_error("the run failed half way");
  } catch (const std::runtime_error&) {
  }
  EXPECT_TRUE(dir.listing().empty()) << "neither the result nor its temporary may remain";
}

TEST(AtomicOutput, RefusesToOverwriteWithoutForce) {
  ScratchDir dir;
  std::ofstream(dir / "run.h5") << "earlier result";
  try {
    AtomicOutput out(dir / "run.h5", AtomicOutput::IfExists::refuse);
    FAIL();
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find((dir / "run.h5").string() + " already exists; refusing to overwrite it"), std::string::npos)
        << msg;
    EXPECT_NE(msg.find("--force"), std::string::npos);
  }
  EXPECT_EQ(contents(dir / "run.h5"), "earlier result");
}

TEST(AtomicOutput, ReplacesWhenForced) {
  ScratchDir dir;
  std::ofstream(dir / "run.txt") << "old";
  AtomicOutput out(dir / "run.txt", AtomicOutput::IfExists::replace);
  std::ofstream(out.temporary()) << "new";
  out.commit();
  EXPECT_EQ(contents(dir / "run.txt"), "new");
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"run.txt"});
}

TEST(AtomicOutput, AFileAppearingDuringTheRunIsNotOverwritten) {
  ScratchDir dir;
  std::filesystem::path kept;
  {
    AtomicOutput out(dir / "run.txt", AtomicOutput::IfExists::refuse);
    std::ofstream(out.temporary()) << "new";
    std::ofstream(dir / "run.txt") << "someone else's";
    try {
      out.commit();
      FAIL();
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(out.temporary().string()), std::string::npos) << "names where it is kept";
    }
    kept = out.temporary();
  }
  EXPECT_EQ(contents(dir / "run.txt"), "someone else's");
  EXPECT_EQ(contents(kept), "new") << "the new output is kept, not lost";
  EXPECT_EQ(kept.filename().string(), "run.kept-" + std::to_string(::getpid()) + ".txt")
      << "under a visible name that no later run removes as a stray temporary";
}

TEST(AtomicOutput, CommitWithoutAFileIsAnError) {
  ScratchDir dir;
  AtomicOutput out(dir / "run.h5", AtomicOutput::IfExists::refuse);
  EXPECT_THROW(out.commit(), Error);
  EXPECT_THROW(AtomicOutput(dir.path() / "", AtomicOutput::IfExists::refuse), Error);
}

}  // namespace
}  // namespace haff::md::io
