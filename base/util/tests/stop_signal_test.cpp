#include "jl2p/util/stop_signal.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/atomic_file.hpp"
#include "jl2p/util/error.hpp"

namespace jl2p {
namespace {

std::size_t entries_in(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

// Outside a StopScope a signal ends the process at once with 130 and the program's line, and
// takes the temporary file of the output being written with it.
TEST(StopSignalDeathTest, ASignalMidWriteEndsAt130AndRemovesTheTemporary) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  testing::DeathTestDir dir;
  const auto killed_while_writing = [&] {
    end_on_signals("prog: interrupted\n");
    AtomicFile file(dir / "out.csv", Overwrite::kRefuse);
    file.stream() << std::string(1 << 20, 'x');
    file.stream().flush();
    ::raise(SIGTERM);
    std::exit(0);  // not reached
  };
  EXPECT_EXIT(killed_while_writing(), ::testing::ExitedWithCode(130), "prog: interrupted");
  EXPECT_EQ(entries_in(dir.path()), 0u);
}

// Once the program has settled its exit (its error printed), a signal ends it with that code and
// no line of its own, still taking the temporary file with it.
TEST(StopSignalDeathTest, ASignalAfterTheExitIsSettledKeepsItsCodeAndAddsNoLine) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  testing::DeathTestDir dir;
  const auto killed_while_ending = [&] {
    end_on_signals("prog: interrupted\n");
    AtomicFile file(dir / "out.csv", Overwrite::kRefuse);
    settle_exit_code(2);
    std::fputs("prog: error: bad input\n", stderr);
    ::raise(SIGTERM);
    std::exit(0);  // not reached
  };
  EXPECT_EXIT(killed_while_ending(), ::testing::ExitedWithCode(2), "^prog: error: bad input\n$");
  EXPECT_EQ(entries_in(dir.path()), 0u);
}

// Inside a scope the first signal is a request the work polls; stop_point throws Interrupted
// naming the phase; the scope's end makes the next signal final again.
TEST(StopSignalDeathTest, InsideAScopeTheFirstSignalIsARequest) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const auto scoped = [] {
    end_on_signals("prog: interrupted\n");
    bool thrown = false;
    {
      const StopScope scope;
      if (stop_requested()) std::exit(3);
      stop_point("nothing");  // no request yet: returns
      ::raise(SIGINT);
      if (!stop_requested()) std::exit(4);
      try {
        stop_point("resampling");
      } catch (const Interrupted& e) {
        thrown = std::string(e.what()) == "interrupted while resampling" &&
                 e.exit_code() == ExitCode::kInterrupted;
      }
    }
    if (!thrown) std::exit(5);
    ::raise(SIGHUP);  // no scope open: the end
    std::exit(0);
  };
  EXPECT_EXIT(scoped(), ::testing::ExitedWithCode(130), "prog: interrupted");
}

TEST(StopSignalDeathTest, ASecondSignalInsideAScopeEndsTheProcess) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const auto insist = [] {
    end_on_signals("prog: interrupted\n");
    const StopScope scope;
    ::raise(SIGINT);
    ::raise(SIGINT);
    std::exit(0);
  };
  EXPECT_EXIT(insist(), ::testing::ExitedWithCode(130), "prog: interrupted");
}

// A reader of standard output that went away stops a motion's scope (it brakes) instead of
// killing the process with the drives on.
TEST(StopSignal, ABrokenPipeInsideAScopeIsAStopRequest) {
  const StopScope scope;
  ::raise(SIGPIPE);
  EXPECT_TRUE(stop_requested());
}

// A request ends with the work of its scope: after the last scope closes, and in a new scope,
// nothing is asked to stop; while an inner scope closes, the outer one's request stands.
TEST(StopSignal, ARequestEndsWithItsScope) {
  {
    const StopScope outer;
    {
      const StopScope inner;
      ::raise(SIGINT);
      EXPECT_TRUE(stop_requested());
    }
    EXPECT_TRUE(stop_requested());
  }
  EXPECT_FALSE(stop_requested());
  EXPECT_NO_THROW(stop_point("writing"));
  const StopScope scope;
  EXPECT_FALSE(stop_requested());
}

// A write past the file-size limit fails with an error naming the file instead of SIGXFSZ
// killing the process (which would leave the temporary behind).
TEST(StopSignalDeathTest, TheFileSizeLimitIsAWriteErrorNotADeath) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  testing::DeathTestDir dir;
  const auto write_past_the_limit = [&] {
    end_on_signals("prog: interrupted\n");
    const rlimit limit{1 << 16, 1 << 16};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    try {
      write_file_atomically(dir / "big.bin", Overwrite::kRefuse,
                            [](std::ostream& out) { out << std::string(1 << 20, 'y'); });
    } catch (const RuntimeError& e) {
      std::exit(std::string(e.what()).find("big.bin") != std::string::npos ? 0 : 1);
    }
    std::exit(2);
  };
  EXPECT_EXIT(write_past_the_limit(), ::testing::ExitedWithCode(0), "");
  EXPECT_EQ(entries_in(dir.path()), 0u);
}

// An output group (a corpus folder) exists whole or not at all: a signal or an exception before
// finish() removes its committed files and the folders it made; finish() keeps them.
TEST(StopSignalDeathTest, ASignalRemovesAnUnfinishedOutputGroup) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  testing::DeathTestDir dir;
  const auto killed_between_files = [&] {
    end_on_signals("prog: interrupted\n");
    OutputGroup group;
    group.make_folders(dir / "corpus" / "splits");
    write_file_atomically(dir / "corpus" / "a.txt", Overwrite::kRefuse,
                          [](std::ostream& out) { out << "a"; });
    group.add(dir / "corpus" / "a.txt");
    write_file_atomically(dir / "corpus" / "splits" / "b.txt", Overwrite::kRefuse,
                          [](std::ostream& out) { out << "b"; });
    group.add(dir / "corpus" / "splits" / "b.txt");
    ::raise(SIGTERM);
    std::exit(0);
  };
  EXPECT_EXIT(killed_between_files(), ::testing::ExitedWithCode(130), "prog: interrupted");
  EXPECT_EQ(entries_in(dir.path()), 0u);
}

// Once finished, a group is the user's: a signal before the group goes out of scope keeps it.
TEST(StopSignalDeathTest, ASignalAfterFinishKeepsTheOutputGroup) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  testing::DeathTestDir dir;
  const auto killed_after_finish = [&] {
    end_on_signals("prog: interrupted\n");
    OutputGroup group;
    group.make_folders(dir / "corpus");
    write_file_atomically(dir / "corpus" / "a.txt", Overwrite::kRefuse,
                          [](std::ostream& out) { out << "a"; });
    group.add(dir / "corpus" / "a.txt");
    group.finish();
    ::raise(SIGTERM);
    std::exit(0);
  };
  EXPECT_EXIT(killed_after_finish(), ::testing::ExitedWithCode(130), "prog: interrupted");
  EXPECT_TRUE(std::filesystem::exists(dir / "corpus" / "a.txt"));
}

TEST(OutputGroup, AnExceptionRemovesItsFilesAndFoldersAndFinishKeepsThem) {
  testing::TempDir dir;
  write_file_atomically(dir / "mine.txt", Overwrite::kRefuse,
                        [](std::ostream& out) { out << "x"; });
  try {
    OutputGroup group;
    group.make_folders(dir / "out" / "deep");
    write_file_atomically(dir / "out" / "deep" / "f.txt", Overwrite::kRefuse,
                          [](std::ostream& out) { out << "f"; });
    group.add(dir / "out" / "deep" / "f.txt");
    throw RuntimeError("disk full");
  } catch (const RuntimeError&) {
  }
  EXPECT_EQ(entries_in(dir.path()), 1u);  // the user's file only
  {
    OutputGroup group;
    group.make_folders(dir / "out");
    write_file_atomically(dir / "out" / "f.txt", Overwrite::kRefuse,
                          [](std::ostream& out) { out << "f"; });
    group.add(dir / "out" / "f.txt");
    group.finish();
    EXPECT_THROW(group.add(dir / "out" / "f.txt"), std::logic_error);
    EXPECT_THROW(group.make_folders(dir / "out" / "more"), std::logic_error);
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "f.txt"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "more"));
}

}  // namespace
}  // namespace jl2p
