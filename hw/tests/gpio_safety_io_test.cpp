// The safety lines: the in-process fake, and the libgpiod implementation where it is built.
// Tests that need a GPIO chip only use simulated ones (gpio-mockup, gpio-sim): toggling a
// line of a real board could drive real hardware.
#include "jl2p/hw/gpio_safety_io.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>

#include "jl2p/util/error.hpp"

#ifdef JL2P_HAVE_GPIOD
#include <gpiod.h>
#endif

namespace jl2p::hw {
namespace {

using ::testing::HasSubstr;

TEST(FakeSafetyIo, RecordsEnableAndReportsTheEstop) {
  FakeSafetyIo io;
  bool pressed = true;
  ASSERT_TRUE(io.read_estop(pressed));
  EXPECT_FALSE(pressed);
  io.press_estop_after_reads(2);
  ASSERT_TRUE(io.read_estop(pressed));
  EXPECT_FALSE(pressed);
  ASSERT_TRUE(io.read_estop(pressed));
  EXPECT_TRUE(pressed);
  io.release_estop();
  io.press_estop_after_reads(-1);
  ASSERT_TRUE(io.read_estop(pressed));
  EXPECT_FALSE(pressed);
  io.fail_reads_after(0);
  EXPECT_FALSE(io.read_estop(pressed));
  ASSERT_TRUE(io.set_enable(true));
  ASSERT_TRUE(io.set_enable(false));
  EXPECT_EQ(io.enable_history(), (std::vector<bool>{true, false}));
  EXPECT_FALSE(io.enabled());
}

#ifdef JL2P_HAVE_GPIOD

TEST(GpioSafetyIo, IsBuiltWithLibgpiod) {
  EXPECT_TRUE(gpio_supported());
}

TEST(GpioSafetyIo, AMissingChipIsAClearError) {
  GpioConfig config;
  config.chip = "gpiochip-jl2p-missing";
  config.estop = GpioLineConfig{3, true};
  try {
    open_gpio_safety_io(config);
    FAIL() << "no error";
  } catch (const RuntimeError& e) {
    EXPECT_THAT(e.what(), HasSubstr("gpio gpiochip-jl2p-missing: cannot open the chip:"));
  }
}

// The name of a simulated GPIO chip with at least 2 lines, if the machine has one.
std::optional<std::string> simulated_chip(std::string& why_not) {
  bool any_chip = false;
  if (std::filesystem::exists("/dev")) {
    for (const auto& entry : std::filesystem::directory_iterator("/dev")) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("gpiochip", 0) != 0) continue;
      any_chip = true;
      gpiod_chip* chip = gpiod_chip_open(entry.path().c_str());
      if (chip == nullptr) continue;
      const std::string label = gpiod_chip_label(chip);
      const unsigned lines = gpiod_chip_num_lines(chip);
      gpiod_chip_close(chip);
      if ((label.find("mockup") != std::string::npos || label.find("sim") != std::string::npos) &&
          lines >= 2) {
        return name;
      }
    }
  }
  why_not = any_chip ? "no simulated GPIO chip (gpio-mockup or gpio-sim) among /dev/gpiochip*; "
                       "tests never toggle a real board's lines"
                     : "no /dev/gpiochip* on this machine (load gpio-mockup or gpio-sim to run)";
  return std::nullopt;
}

TEST(GpioSafetyIo, DrivesEnableAndReadsEstopOnASimulatedChip) {
  std::string why_not;
  const auto chip = simulated_chip(why_not);
  if (!chip) GTEST_SKIP() << why_not;
  GpioConfig config;
  config.chip = *chip;
  config.enable = GpioLineConfig{0, false};
  config.estop = GpioLineConfig{1, true};
  auto io = open_gpio_safety_io(config);
  EXPECT_TRUE(io->set_enable(true));
  bool pressed = false;
  EXPECT_TRUE(io->read_estop(pressed));
  EXPECT_TRUE(io->set_enable(false));
  // The lines are ours while `io` lives: a second user is refused, by name.
  try {
    open_gpio_safety_io(config);
    FAIL() << "no error";
  } catch (const RuntimeError& e) {
    EXPECT_THAT(e.what(), HasSubstr("line 0 (enable): cannot request the line"));
  }
}

#else

TEST(GpioSafetyIo, SaysItIsNotBuilt) {
  EXPECT_FALSE(gpio_supported());
  EXPECT_THROW(open_gpio_safety_io(GpioConfig{}), RuntimeError);
}

#endif

}  // namespace
}  // namespace jl2p::hw
