#include "jl2p/util/binary_file.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "jl2p/testing/temp_dir.hpp"
#include "jl2p/util/read_file.hpp"

namespace jl2p {
namespace {

constexpr std::string_view kMagic = "JL2PTEST";

void write_sample(const std::filesystem::path& path) {
  BinaryWriter writer;
  writer.put<std::uint32_t>(42);
  writer.put_string("hello");
  const std::vector<float> weights = {1.5f, -2.0f, 3.25f};
  writer.put_array<float>(weights);
  writer.write_file(path, kMagic, 1, Overwrite::kRefuse);
}

std::string error_opening(const std::filesystem::path& path, std::uint32_t max_version = 1) {
  try {
    BinaryReader::open(path, kMagic, max_version);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(BinaryFile, RoundTripsEveryFieldKind) {
  testing::TempDir dir;
  write_sample(dir / "f.bin");
  auto reader = BinaryReader::open(dir / "f.bin", kMagic, 1);
  EXPECT_EQ(reader.version(), 1u);
  EXPECT_EQ(reader.get<std::uint32_t>("answer"), 42u);
  EXPECT_EQ(reader.get_string("name"), "hello");
  EXPECT_EQ(reader.get_array<float>("weights"), (std::vector<float>{1.5f, -2.0f, 3.25f}));
  EXPECT_NO_THROW(reader.expect_end());
}

TEST(BinaryFile, EveryTruncationIsAClearError) {
  testing::TempDir dir;
  write_sample(dir / "f.bin");
  const std::string content = read_file(dir / "f.bin");
  for (std::size_t size = 0; size < content.size(); ++size) {
    const auto cut = dir / ("cut" + std::to_string(size));
    std::ofstream(cut, std::ios::binary).write(content.data(), static_cast<std::streamsize>(size));
    const std::string message = error_opening(cut);
    EXPECT_FALSE(message.empty()) << "truncated to " << size << " bytes was accepted";
    EXPECT_EQ(message.rfind(cut.string(), 0), 0u) << message;
  }
}

TEST(BinaryFile, FlippedPayloadByteFailsTheChecksum) {
  testing::TempDir dir;
  write_sample(dir / "f.bin");
  std::string content = read_file(dir / "f.bin");
  content[kBinaryHeaderSize + 6] ^= 0x10;
  std::ofstream(dir / "bad.bin", std::ios::binary) << content;
  EXPECT_NE(error_opening(dir / "bad.bin").find("checksum mismatch"), std::string::npos);
}

TEST(BinaryFile, WrongMagicAndNewerVersionAreRejected) {
  testing::TempDir dir;
  BinaryWriter writer;
  writer.put<int>(1);
  writer.write_file(dir / "other.bin", "JL2POTHR", 1, Overwrite::kRefuse);
  writer.write_file(dir / "v3.bin", kMagic, 3, Overwrite::kRefuse);
  EXPECT_NE(error_opening(dir / "other.bin").find("wrong magic"), std::string::npos);
  EXPECT_NE(error_opening(dir / "v3.bin", 2).find("format version 3 is not supported"),
            std::string::npos);
}

TEST(BinaryFile, ReadingPastTheLastFieldNamesTheField) {
  testing::TempDir dir;
  write_sample(dir / "f.bin");
  auto reader = BinaryReader::open(dir / "f.bin", kMagic, 1);
  reader.get<std::uint32_t>("answer");
  reader.get_string("name");
  reader.get_array<float>("weights");
  try {
    reader.get<double>("learning rate");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'learning rate'"), std::string::npos) << e.what();
  }
}

// A device or an oversized file is refused before anything is allocated, naming the file.
TEST(ReadFile, ADeviceOrAnOversizedFileIsRefusedBeforeItIsRead) {
  EXPECT_THROW(
      {
        try {
          read_file("/dev/zero");
        } catch (const InputError& e) {
          EXPECT_STREQ(e.what(), "/dev/zero: is not a regular file (a device, a pipe or a socket)");
          throw;
        }
      },
      InputError);
  testing::TempDir dir;
  write_sample(dir / "f.bin");
  try {
    read_file(dir / "f.bin", 10);
    ADD_FAILURE() << "read a file over its limit";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bytes, over the 10 bytes an input may have"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace jl2p
