// The Dynamixel 2.0 and Feetech SCS/STS codecs on byte vectors, the published ones first
// (ROBOTIS e-Manual, Protocol 2.0 examples; Feetech SCS/STS protocol manual).
#include <gtest/gtest.h>

#include <random>

#include "servo_bus/dynamixel_protocol.hpp"
#include "servo_bus/feetech_protocol.hpp"

namespace jl2p::hw {
namespace {

Bytes hex(std::initializer_list<int> values) {
  Bytes out;
  for (int v : values) out.push_back(static_cast<std::uint8_t>(v));
  return out;
}

TEST(DynamixelProtocol, EncodesThePublishedInstructionPackets) {
  const dynamixel::Protocol p;
  EXPECT_EQ(p.ping(1), hex({0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x03, 0x00, 0x01, 0x19, 0x4E}));
  EXPECT_EQ(p.read(1, 132, 4), hex({0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x07, 0x00, 0x02, 0x84, 0x00,
                                    0x04, 0x00, 0x1D, 0x15}));
  EXPECT_EQ(p.write(1, 116, hex({0x00, 0x02, 0x00, 0x00})),
            hex({0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x09, 0x00, 0x03, 0x74, 0x00, 0x00, 0x02, 0x00, 0x00,
                 0xCA, 0x89}));
  EXPECT_EQ(p.sync_read(132, 4, hex({1, 2})),
            hex({0xFF, 0xFF, 0xFD, 0x00, 0xFE, 0x09, 0x00, 0x82, 0x84, 0x00, 0x04, 0x00, 0x01, 0x02,
                 0xCE, 0xFA}));
  EXPECT_EQ(p.sync_write(116, 4, hex({1, 2}), hex({0x96, 0, 0, 0, 0xAA, 0, 0, 0})),
            hex({0xFF, 0xFF, 0xFD, 0x00, 0xFE, 0x11, 0x00, 0x83, 0x74, 0x00, 0x04, 0x00,
                 0x01, 0x96, 0x00, 0x00, 0x00, 0x02, 0xAA, 0x00, 0x00, 0x00, 0x82, 0x87}));
}

TEST(DynamixelProtocol, DecodesThePublishedStatusPackets) {
  const dynamixel::Protocol p;
  // Ping reply of an XM430 (model 1030, firmware 38).
  const Bytes ping_status =
      hex({0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x07, 0x00, 0x55, 0x00, 0x06, 0x04, 0x26, 0x65, 0x5D});
  DecodeResult r = p.decode(ping_status);
  ASSERT_EQ(r.status, DecodeStatus::kComplete);
  EXPECT_EQ(r.consumed, ping_status.size());
  ServoReply reply;
  ASSERT_TRUE(p.to_reply(r.packet, reply));
  EXPECT_EQ(reply.id, 1);
  EXPECT_EQ(reply.error, 0);
  EXPECT_EQ(reply.data, hex({0x06, 0x04, 0x26}));
  // Present position 166.
  const Bytes read_status = hex(
      {0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x08, 0x00, 0x55, 0x00, 0xA6, 0x00, 0x00, 0x00, 0x8C, 0xC0});
  r = p.decode(read_status);
  ASSERT_EQ(r.status, DecodeStatus::kComplete);
  ASSERT_TRUE(p.to_reply(r.packet, reply));
  EXPECT_EQ(p.decode_value(reply.data.data(), 4), 166);
  // Write reply, no parameters.
  r = p.decode(hex({0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x04, 0x00, 0x55, 0x00, 0xA1, 0x0C}));
  ASSERT_EQ(r.status, DecodeStatus::kComplete);
  ASSERT_TRUE(p.to_reply(r.packet, reply));
  EXPECT_TRUE(reply.data.empty());
}

TEST(DynamixelProtocol, Crc16IsTheBuypassVariant) {
  // CRC-16/BUYPASS check value: CRC of the ASCII "123456789".
  const Bytes check = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(dynamixel::crc16(check), 0xFEE8);
}

TEST(DynamixelProtocol, StuffsTheHeaderOutOfTheParameters) {
  const dynamixel::Protocol p;
  // Writing FF FF FD 7F: the parameters hold the header's start, which goes out as FF FF FD FD.
  const Bytes packet = p.write(1, 0x1234, hex({0xFF, 0xFF, 0xFD, 0x7F}));
  const Bytes body(packet.begin() + 7, packet.end() - 2);
  EXPECT_EQ(body, hex({0x03, 0x34, 0x12, 0xFF, 0xFF, 0xFD, 0xFD, 0x7F}));
  EXPECT_EQ(packet[5] | (packet[6] << 8), 10);  // length counts the stuffed bytes
  const DecodeResult r = p.decode(packet);
  ASSERT_EQ(r.status, DecodeStatus::kComplete);
  EXPECT_EQ(r.packet.params, hex({0x34, 0x12, 0xFF, 0xFF, 0xFD, 0x7F}));
}

TEST(DynamixelProtocol, RoundTripsRandomPacketsThroughNoiseAndSplits) {
  const dynamixel::Protocol p;
  std::mt19937 rng(5);
  for (int trial = 0; trial < 500; ++trial) {
    Bytes params(rng() % 40);
    // Bytes biased to FF/FD so that stuffing happens often.
    for (auto& b : params)
      b = static_cast<std::uint8_t>(rng() % 3 == 0 ? 0xFF : rng() % 3 == 0 ? 0xFD : rng());
    const auto id = static_cast<std::uint8_t>(rng() % 253);
    const Bytes packet = dynamixel::encode_packet(id, dynamixel::kWrite, params);
    Bytes stream = hex({0x00, 0xFF, 0xFF, 0x12});  // garbage before the packet
    stream.insert(stream.end(), packet.begin(), packet.end());
    // Every prefix is "need more"; the whole stream decodes to the packet.
    const std::size_t cut = rng() % stream.size();
    EXPECT_EQ(p.decode(std::span(stream).first(cut)).status, DecodeStatus::kNeedMore);
    const DecodeResult r = p.decode(stream);
    ASSERT_EQ(r.status, DecodeStatus::kComplete) << trial;
    EXPECT_EQ(r.consumed, stream.size());
    EXPECT_EQ(r.packet.id, id);
    EXPECT_EQ(r.packet.code, dynamixel::kWrite);
    EXPECT_EQ(r.packet.params, params);
  }
}

TEST(DynamixelProtocol, RejectsACorruptedCrcAndImpossibleLengths) {
  const dynamixel::Protocol p;
  Bytes packet = p.ping(1);
  packet[packet.size() - 1] ^= 0x01;
  DecodeResult r = p.decode(packet);
  EXPECT_EQ(r.status, DecodeStatus::kBadCheck);
  EXPECT_EQ(r.consumed, packet.size());
  r = p.decode(hex({0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x01, 0x00, 0x55}));
  EXPECT_EQ(r.status, DecodeStatus::kMalformed);
  // An unstuffed FF FF FD inside the body with a valid CRC is malformed.
  Bytes bad = hex({0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x06, 0x00, 0x55, 0xFF, 0xFF, 0xFD});
  const std::uint16_t crc = dynamixel::crc16(bad);
  bad.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  bad.push_back(static_cast<std::uint8_t>(crc >> 8));
  EXPECT_EQ(p.decode(bad).status, DecodeStatus::kMalformed);
}

TEST(DynamixelProtocol, ValuesAreLittleEndianTwosComplement) {
  const dynamixel::Protocol p;
  std::uint8_t bytes[4];
  p.encode_value(-2, 4, bytes);
  EXPECT_EQ(Bytes(bytes, bytes + 4), hex({0xFE, 0xFF, 0xFF, 0xFF}));
  EXPECT_EQ(p.decode_value(bytes, 4), -2);
  p.encode_value(4095, 2, bytes);
  EXPECT_EQ(p.decode_value(bytes, 2), 4095);
  EXPECT_EQ(p.describe_error(0x84),
            "data range error, hardware error alert (see Hardware Error Status)");
  EXPECT_EQ(p.describe_error(0x80), "hardware error alert (see Hardware Error Status)");
}

TEST(FeetechProtocol, EncodesThePublishedPackets) {
  const feetech::Protocol p(feetech::Series::kSts);
  EXPECT_EQ(p.ping(1), hex({0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB}));
  // Read present position (address 0x38, 2 bytes) of ID 1.
  EXPECT_EQ(p.read(1, 0x38, 2), hex({0xFF, 0xFF, 0x01, 0x04, 0x02, 0x38, 0x02, 0xBE}));
  // Goal position 2048 (0x0800, little-endian on STS) to ID 1 at address 0x2A.
  std::uint8_t value[2];
  p.encode_value(2048, 2, value);
  EXPECT_EQ(p.write(1, 0x2A, value), hex({0xFF, 0xFF, 0x01, 0x05, 0x03, 0x2A, 0x00, 0x08, 0xC4}));
  // Sync packets, checksums by hand: ~(FE+06+82+38+02+01+02 = 0x1C3) = 0x3C.
  EXPECT_EQ(p.sync_read(0x38, 2, hex({1, 2})),
            hex({0xFF, 0xFF, 0xFE, 0x06, 0x82, 0x38, 0x02, 0x01, 0x02, 0x3C}));
  EXPECT_EQ(
      p.sync_write(0x2A, 2, hex({1, 2}), hex({0x00, 0x08, 0xFF, 0x0F})),
      hex({0xFF, 0xFF, 0xFE, 0x0A, 0x83, 0x2A, 0x02, 0x01, 0x00, 0x08, 0x02, 0xFF, 0x0F, 0x2F}));
}

TEST(FeetechProtocol, DecodesStatusPacketsAndChecksTheChecksum) {
  const feetech::Protocol p(feetech::Series::kSts);
  // Ping reply of ID 1 after line noise (a run of FF).
  const Bytes stream = hex({0xFF, 0xFF, 0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC});
  DecodeResult r = p.decode(stream);
  ASSERT_EQ(r.status, DecodeStatus::kComplete);
  EXPECT_EQ(r.consumed, stream.size());
  ServoReply reply;
  ASSERT_TRUE(p.to_reply(r.packet, reply));
  EXPECT_EQ(reply.id, 1);
  EXPECT_EQ(reply.error, 0);
  Bytes bad = hex({0xFF, 0xFF, 0x01, 0x04, 0x00, 0x00, 0x08, 0x00});
  EXPECT_EQ(p.decode(bad).status, DecodeStatus::kBadCheck);
  bad.back() = feetech::checksum(std::span(bad).subspan(2, bad.size() - 3));
  r = p.decode(bad);
  ASSERT_EQ(r.status, DecodeStatus::kComplete);
  EXPECT_EQ(p.decode_value(r.packet.params.data(), 2), 2048);
  EXPECT_EQ(p.decode(hex({0xFF, 0xFF, 0x01, 0x04, 0x00})).status, DecodeStatus::kNeedMore);
  EXPECT_EQ(p.decode(hex({0xFF, 0xFF, 0x01, 0x01, 0x00})).status, DecodeStatus::kMalformed);
  EXPECT_EQ(p.describe_error(feetech::kOverheat | feetech::kOverload), "overheating, overload");
}

TEST(FeetechProtocol, SignAndMagnitudeAndByteOrderPerSeries) {
  const feetech::Protocol sts(feetech::Series::kSts);
  const feetech::Protocol scs(feetech::Series::kScs);
  std::uint8_t bytes[2];
  sts.encode_value(-100, 2, bytes);
  EXPECT_EQ(Bytes(bytes, bytes + 2), hex({0x64, 0x80}));  // bit 15 is the sign
  EXPECT_EQ(sts.decode_value(bytes, 2), -100);
  scs.encode_value(1000, 2, bytes);
  EXPECT_EQ(Bytes(bytes, bytes + 2), hex({0x03, 0xE8}));  // big-endian
  EXPECT_EQ(scs.decode_value(bytes, 2), 1000);
  EXPECT_THROW(sts.encode_value(40000, 2, bytes), std::invalid_argument);
  EXPECT_THROW(sts.read(1, 0x100, 2), std::invalid_argument);
}

}  // namespace
}  // namespace jl2p::hw
