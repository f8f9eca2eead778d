#include "jl2p/util/atomic_file.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>

#include <fstream>
#include <sstream>
#include <string>

#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p {
namespace {

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::size_t entries_in(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicFile, CommitWritesTheWholeFileAndLeavesNoTemporary) {
  testing::TempDir dir;
  write_file_atomically(dir / "out.csv", Overwrite::kRefuse,
                        [](std::ostream& out) { out << "time_s,a\n0,1\n"; });
  EXPECT_EQ(slurp(dir / "out.csv"), "time_s,a\n0,1\n");
  EXPECT_EQ(entries_in(dir.path()), 1u);
}

TEST(AtomicFile, ExceptionInWriterLeavesNoFile) {
  testing::TempDir dir;
  EXPECT_THROW(write_file_atomically(dir / "out.csv", Overwrite::kRefuse,
                                     [](std::ostream& out) {
                                       out << std::string(200000, 'x');
                                       throw std::runtime_error("generator failed");
                                     }),
               std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir / "out.csv"));
  EXPECT_EQ(entries_in(dir.path()), 0u);
}

TEST(AtomicFile, ExceptionInWriterKeepsTheOldContent) {
  testing::TempDir dir;
  write_file_atomically(dir / "model.bin", Overwrite::kRefuse,
                        [](std::ostream& out) { out << "old"; });
  EXPECT_THROW(write_file_atomically(dir / "model.bin", Overwrite::kReplace,
                                     [](std::ostream& out) {
                                       out << "new, half";
                                       throw std::runtime_error("interrupted");
                                     }),
               std::runtime_error);
  EXPECT_EQ(slurp(dir / "model.bin"), "old");
  EXPECT_EQ(entries_in(dir.path()), 1u);
}

TEST(AtomicFile, RefusesToOverwriteAnExistingFile) {
  testing::TempDir dir;
  write_file_atomically(dir / "traj.csv", Overwrite::kRefuse,
                        [](std::ostream& out) { out << "mine"; });
  try {
    write_file_atomically(dir / "traj.csv", Overwrite::kRefuse,
                          [](std::ostream& out) { out << "x"; });
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("traj.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--force"), std::string::npos) << e.what();
    EXPECT_EQ(e.exit_code(), ExitCode::kBadInput);
  }
  EXPECT_EQ(slurp(dir / "traj.csv"), "mine");
}

TEST(AtomicFile, RefusalHoldsWhenTheTargetAppearsDuringTheWrite) {
  testing::TempDir dir;
  AtomicFile file(dir / "race.csv", Overwrite::kRefuse);
  file.stream() << "ours";
  { std::ofstream(dir / "race.csv") << "theirs"; }
  EXPECT_THROW(file.commit(), InputError);
  EXPECT_EQ(slurp(dir / "race.csv"), "theirs");
}

TEST(AtomicFile, ReplaceOverwritesWhenAsked) {
  testing::TempDir dir;
  write_file_atomically(dir / "a.txt", Overwrite::kRefuse, [](std::ostream& out) { out << "1"; });
  write_file_atomically(dir / "a.txt", Overwrite::kReplace, [](std::ostream& out) { out << "2"; });
  EXPECT_EQ(slurp(dir / "a.txt"), "2");
}

TEST(AtomicFile, MissingDirectoryIsABadInputNamingIt) {
  testing::TempDir dir;
  try {
    AtomicFile file(dir / "no" / "such" / "out.csv");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
}

// A write that fails midway (here: the file-size limit, as a full disk would) must leave
// neither a partial file nor a temporary, and keep an existing file's content.
TEST(AtomicFileDeathTest, WriteErrorMidwayLeavesTheTargetUntouched) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  testing::DeathTestDir dir;
  // The child runs this line too, on the same directory: kReplace, the same content.
  write_file_atomically(dir / "big.bin", Overwrite::kReplace,
                        [](std::ostream& out) { out << "old"; });
  const auto write_past_the_limit = [&] {
    ::signal(SIGXFSZ, SIG_IGN);  // make the kernel return EFBIG instead of killing us
    const rlimit limit{1 << 16, 1 << 16};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    bool reported = false;
    try {
      write_file_atomically(dir / "big.bin", Overwrite::kReplace, [](std::ostream& out) {
        for (int i = 0; i < 64; ++i) out << std::string(1 << 14, 'y');
      });
    } catch (const RuntimeError& e) {
      reported = std::string(e.what()).find("write failed") != std::string::npos;
    }
    const bool intact = slurp(dir / "big.bin") == "old" && entries_in(dir.path()) == 1;
    std::exit(reported && intact ? 0 : 1);
  };
  EXPECT_EXIT(write_past_the_limit(), ::testing::ExitedWithCode(0), "");
  EXPECT_EQ(slurp(dir / "big.bin"), "old");
  EXPECT_EQ(entries_in(dir.path()), 1u);
}

}  // namespace
}  // namespace jl2p
