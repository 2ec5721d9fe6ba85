#include "robot/drivers/ur_rtde/rtde_protocol.h"

#include <gtest/gtest.h>

namespace packbot::robot::ur {
namespace {

TEST(RtdeProtocol, PackagesAreSizeThenTypeThenPayloadBigEndian) {
  // REQUEST_PROTOCOL_VERSION asking for version 2: 00 05 56 00 02 (the RTDE guide's example).
  PayloadWriter w;
  w.U16(2);
  const std::vector<std::uint8_t> bytes = EncodePackage(RtdePackageType::kRequestProtocolVersion, w.bytes());
  EXPECT_EQ(bytes, (std::vector<std::uint8_t>{0x00, 0x05, 'V', 0x00, 0x02}));
}

TEST(RtdeProtocol, TheDecoderSplitsAStreamAtAnyBoundary) {
  std::vector<std::uint8_t> stream;
  for (int i = 0; i < 3; ++i) {
    const auto p = EncodePackage(RtdePackageType::kStart, {static_cast<std::uint8_t>(i)});
    stream.insert(stream.end(), p.begin(), p.end());
  }
  RtdeDecoder d;
  int got = 0;
  for (std::uint8_t b : stream) {
    d.Feed(&b, 1);
    while (auto p = d.Next()) {
      EXPECT_EQ(p->type, RtdePackageType::kStart);
      ASSERT_EQ(p->payload.size(), 1u);
      EXPECT_EQ(p->payload[0], got);
      ++got;
    }
  }
  EXPECT_EQ(got, 3);
  EXPECT_EQ(d.buffered(), 0u);
}

TEST(RtdeProtocol, ShortSizesAndUnknownTypesAreMalformed) {
  RtdeDecoder a;
  const std::uint8_t short_size[] = {0x00, 0x02, 'U'};
  a.Feed(short_size, 3);
  EXPECT_THROW(a.Next(), RtdeProtocolError);
  RtdeDecoder b;
  const std::uint8_t unknown[] = {0x00, 0x03, 'Z'};
  b.Feed(unknown, 3);
  EXPECT_THROW(b.Next(), RtdeProtocolError);
}

TEST(RtdeProtocol, EveryTypeRoundTripsInARecipe) {
  const std::vector<RtdeType> types = {RtdeType::kBool,     RtdeType::kUint8,    RtdeType::kUint32,
                                       RtdeType::kUint64,   RtdeType::kInt32,    RtdeType::kDouble,
                                       RtdeType::kVector3d, RtdeType::kVector6d, RtdeType::kVector6Int32,
                                       RtdeType::kVector6Uint32};
  const std::vector<RtdeValue> values = {true,
                                         std::uint8_t{200},
                                         std::uint32_t{0xDEADBEEF},
                                         std::uint64_t{0x0102030405060708ull},
                                         std::int32_t{-7},
                                         -1.25,
                                         std::array<double, 3>{1, 2, 3},
                                         std::array<double, 6>{0.1, -0.2, 0.3, -0.4, 0.5, -0.6},
                                         std::array<std::int32_t, 6>{-1, 2, -3, 4, -5, 6},
                                         std::array<std::uint32_t, 6>{1, 2, 3, 4, 5, 6}};
  const auto payload = EncodeDataPayload(4, types, values);
  std::size_t size = 1;
  for (RtdeType t : types) size += RtdeTypeSize(t);
  EXPECT_EQ(payload.size(), size);
  std::uint8_t id = 0;
  EXPECT_EQ(DecodeDataPayload(payload, types, &id), values);
  EXPECT_EQ(id, 4);
  // A payload one byte short, or a value of the wrong type.
  std::vector<std::uint8_t> cut(payload.begin(), payload.end() - 1);
  EXPECT_THROW(DecodeDataPayload(cut, types, nullptr), RtdeProtocolError);
  EXPECT_THROW(EncodeDataPayload(1, {RtdeType::kDouble}, {std::int32_t{1}}), std::invalid_argument);
}

TEST(RtdeProtocol, TypeNamesAreTheGuides) {
  EXPECT_STREQ(RtdeTypeName(RtdeType::kVector6d), "VECTOR6D");
  EXPECT_EQ(RtdeTypeFromName("VECTOR6INT32"), RtdeType::kVector6Int32);
  EXPECT_FALSE(RtdeTypeFromName("NOT_FOUND").has_value());
  EXPECT_FALSE(RtdeTypeFromName("IN_USE").has_value());
}

TEST(RtdeProtocol, TextMessagesAndNameListsRoundTrip) {
  const RtdeTextMessage m{"hello", "src", RtdeMessageLevel::kWarning};
  const RtdeTextMessage back = DecodeTextMessage(EncodeTextMessage(m));
  EXPECT_EQ(back.message, "hello");
  EXPECT_EQ(back.source, "src");
  EXPECT_EQ(back.level, RtdeMessageLevel::kWarning);
  EXPECT_THROW(DecodeTextMessage({5, 'a'}), RtdeProtocolError);
  EXPECT_EQ(SplitNames("a,b,c"), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_TRUE(SplitNames("").empty());
  EXPECT_EQ(JoinNames({"x", "y"}), "x,y");
}

}  // namespace
}  // namespace packbot::robot::ur
