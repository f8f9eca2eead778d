#include "jl2p/util/progress.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

#include "jl2p/util/log.hpp"

namespace jl2p {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(ProgressBar, PlainModePrintsOneLinePerTenthAndAFinalLine) {
  std::ostringstream out;
  {
    ProgressBar bar("synth", 1000, ProgressStyle::kPlainLines, &out);
    for (int i = 0; i < 1000; ++i) {
      bar.set_status("seed 7");
      bar.advance();
    }
  }
  const auto lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), 10u) << out.str();  // 10%..90%, then the final line
  EXPECT_EQ(lines.front().rfind("synth  100/1000  10%", 0), 0u) << lines.front();
  EXPECT_NE(lines.back().find("1000/1000  100%"), std::string::npos) << lines.back();
  EXPECT_NE(lines.back().find("done in"), std::string::npos) << lines.back();
  EXPECT_NE(lines.back().find("seed 7"), std::string::npos) << lines.back();
  EXPECT_EQ(out.str().find('\r'), std::string::npos);
  EXPECT_EQ(out.str().find('\033'), std::string::npos);
}

TEST(ProgressBar, TerminalModeRedrawsInPlace) {
  std::ostringstream out;
  ProgressBar bar("train", 4, ProgressStyle::kTerminal, &out);
  bar.advance(2);
  bar.advance(2);
  bar.finish();
  bar.finish();  // idempotent
  const std::string text = out.str();
  EXPECT_EQ(text.rfind("\r\033[Ktrain [##########..........]", 0), 0u) << text;
  EXPECT_NE(text.find("[####################]  4/4  100%"), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
}

// Work that fails leaves its error as the last word: no "done" line, the terminal bar erased.
TEST(ProgressBar, AFailureUnwindingThroughItPrintsNoDoneLine) {
  for (const ProgressStyle style : {ProgressStyle::kPlainLines, ProgressStyle::kTerminal}) {
    std::ostringstream out;
    try {
      ProgressBar bar("retarget", 10, style, &out);
      bar.advance(3);
      throw std::runtime_error("bad frame");
    } catch (const std::runtime_error&) {
    }
    EXPECT_EQ(out.str().find("done in"), std::string::npos) << out.str();
    if (style == ProgressStyle::kTerminal) {
      EXPECT_GE(out.str().size(), 4u);
      EXPECT_EQ(out.str().substr(out.str().size() - 4), "\r\033[K") << out.str();
    }
  }
}

TEST(ProgressBar, QuietLogLevelSilencesIt) {
  const LogLevel before = log_level();
  set_log_level(LogLevel::kWarn);
  std::ostringstream out;
  {
    ProgressBar bar("x", 10, ProgressStyle::kPlainLines, &out);
    bar.advance(10);
  }
  set_log_level(before);
  EXPECT_TRUE(out.str().empty());
}

}  // namespace
}  // namespace jl2p
