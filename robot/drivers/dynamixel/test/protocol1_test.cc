#include "robot/drivers/dynamixel/protocol1.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "robot/drivers/dynamixel/mx64.h"

namespace packbot::robot::dynamixel {
namespace {

using Bytes = std::vector<std::uint8_t>;

// The e-Manual's Protocol 1.0 examples.
TEST(Protocol1, EncodesTheManualsExamples) {
  EXPECT_EQ(EncodePing(1), (Bytes{0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB}));
  EXPECT_EQ(EncodeRead(1, 0x2B, 1), (Bytes{0xFF, 0xFF, 0x01, 0x04, 0x02, 0x2B, 0x01, 0xCC}));
  EXPECT_EQ(EncodeWrite(kBroadcastId, 0x03, {0x01}), (Bytes{0xFF, 0xFF, 0xFE, 0x04, 0x03, 0x03, 0x01, 0xF6}));
  // SYNC_WRITE of goal position and speed (4 bytes from 0x1E) to ids 0-3.
  const Bytes sync = EncodeSyncWrite(0x1E, 4,
                                     {{0, {0x10, 0x00, 0x50, 0x01}},
                                      {1, {0x20, 0x02, 0x60, 0x03}},
                                      {2, {0x30, 0x00, 0x70, 0x01}},
                                      {3, {0x20, 0x02, 0x80, 0x03}}});
  EXPECT_EQ(sync, (Bytes{0xFF, 0xFF, 0xFE, 0x18, 0x83, 0x1E, 0x04, 0x00, 0x10, 0x00, 0x50, 0x01, 0x01, 0x20,
                         0x02, 0x60, 0x03, 0x02, 0x30, 0x00, 0x70, 0x01, 0x03, 0x20, 0x02, 0x80, 0x03, 0x12}));
  EXPECT_THROW(EncodeSyncWrite(0x1E, 4, {{0, {0x10}}}), std::invalid_argument);
  EXPECT_THROW(EncodeInstruction(0xFF, Instruction::kPing), std::invalid_argument);
  EXPECT_THROW(EncodeWrite(1, 0, Bytes(253)), std::invalid_argument);
}

TEST(Protocol1, DecoderSkipsGarbageAndDropsBadChecksums) {
  PacketDecoder d;
  Bytes stream = {0x00, 0x13, 0xFF};  // garbage, including a lone 0xFF
  const Bytes good = EncodeStatus(1, 0, {0x20, 0x00});
  Bytes bad = EncodeStatus(2, 0, {0x01});
  bad.back() ^= 0x01;
  stream.insert(stream.end(), bad.begin(), bad.end());
  stream.insert(stream.end(), good.begin(), good.end());
  // Fed a byte at a time, as a slow line delivers it.
  std::vector<Packet> out;
  for (std::uint8_t b : stream) {
    d.Feed(&b, 1);
    while (auto p = d.Next()) out.push_back(*p);
  }
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].id, 1);
  EXPECT_EQ(out[0].code, 0);
  EXPECT_EQ(out[0].params, (Bytes{0x20, 0x00}));
  EXPECT_EQ(d.checksum_failures(), 1);
  EXPECT_GT(d.skipped_bytes(), 0);
  EXPECT_EQ(d.pending(), 0u);
}

TEST(Protocol1, DecoderWaitsForPartialPacketsAndHandlesTripleHeaders) {
  PacketDecoder d;
  Bytes p = EncodeStatus(7, kOverloadError, {0x01, 0x02, 0x03});
  Bytes stream = {0xFF};  // 0xFF 0xFF 0xFF 0x07 ...: the first 0xFF is noise
  stream.insert(stream.end(), p.begin(), p.end());
  d.Feed(stream.data(), 5);
  EXPECT_FALSE(d.Next().has_value());
  d.Feed(stream.data() + 5, stream.size() - 5);
  const auto got = d.Next();
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->id, 7);
  EXPECT_EQ(got->code, kOverloadError);
  EXPECT_EQ(got->params.size(), 3u);
  EXPECT_EQ(DescribeStatusError(kOverloadError | kOverheatingError), "overheating, overload");
  EXPECT_EQ(DescribeStatusError(0), "none");
}

TEST(Mx64, UnitsRoundTrip) {
  EXPECT_EQ(mx64::TicksFromRad(0.0), 2048);
  EXPECT_NEAR(mx64::RadFromTicks(mx64::TicksFromRad(1.0)), 1.0, mx64::kRadPerTick);
  EXPECT_EQ(mx64::TicksFromRad(100.0), 4095);
  EXPECT_EQ(mx64::TicksFromRad(-100.0), 0);
  EXPECT_NEAR(mx64::LoadFraction(1023), 1.0, 1e-12);
  EXPECT_NEAR(mx64::LoadFraction(1024 + 512), -512.0 / 1023, 1e-12);
  EXPECT_EQ(Word(0x1234), (Bytes{0x34, 0x12}));
  EXPECT_EQ(WordAt({0x34, 0x12}, 0), 0x1234);
}

}  // namespace
}  // namespace packbot::robot::dynamixel
