#include "robot/drivers/ur_rtde/rtde_client.h"

#include <gtest/gtest.h>

#include <string>

#include "robot/drivers/net/tcp_stream.h"
#include "robot/drivers/ur_rtde/fake_ur_controller.h"

namespace packbot::robot::ur {
namespace {

RtdeClient Connect(const FakeUrController& fake, double reply_timeout_s = 1.0) {
  return RtdeClient(drivers::TcpStream::Connect("127.0.0.1", fake.rtde_port(), 1.0),
                    RtdeClientOptions{reply_timeout_s, 100});
}

RtdeErrorKind KindOf(const std::function<void()>& f, std::string* message = nullptr) {
  try {
    f();
  } catch (const RtdeError& e) {
    if (message) *message = e.what();
    return e.kind();
  }
  ADD_FAILURE() << "no RtdeError";
  return RtdeErrorKind::kTimeout;
}

TEST(RtdeClient, NegotiatesSetsUpAndStreamsFromTheFakeController) {
  FakeUrController fake;
  RtdeClient c = Connect(fake);
  c.NegotiateProtocolVersion(2);
  const UrControlVersion v = c.GetControllerVersion();
  EXPECT_EQ(v.major, 5u);
  const RtdeRecipe out = c.SetupOutputs({"timestamp", "actual_q", "robot_mode"}, 125.0);
  EXPECT_EQ(out.types,
            (std::vector<RtdeType>{RtdeType::kDouble, RtdeType::kVector6d, RtdeType::kInt32}));
  EXPECT_EQ(out.IndexOf("actual_q"), 1u);
  c.Start();
  double last = -1.0;
  for (int i = 0; i < 5; ++i) {
    const auto values = c.ReceiveOutputs(1.0);
    ASSERT_TRUE(values);
    const double t = std::get<double>((*values)[0]);
    EXPECT_GT(t, last);
    last = t;
    EXPECT_EQ(std::get<std::int32_t>((*values)[2]), 7);
    const auto q = std::get<std::array<double, 6>>((*values)[1]);
    EXPECT_NEAR(q[1], -1.5708, 1e-9);
  }
  c.Pause();
  EXPECT_FALSE(fake.streaming());
}

TEST(RtdeClient, ARefusedVersionSaysWhichControllersSpeakOnlyVersionOne) {
  FakeUrControllerOptions o;
  o.highest_protocol_version = 1;
  FakeUrController fake(o);
  RtdeClient c = Connect(fake);
  std::string m;
  EXPECT_EQ(KindOf([&] { c.NegotiateProtocolVersion(2); }, &m), RtdeErrorKind::kRefused);
  EXPECT_NE(m.find("version 1"), std::string::npos) << m;
  // Recipes need version 2.
  EXPECT_EQ(KindOf([&] { c.SetupOutputs({"timestamp"}, 125.0); }), RtdeErrorKind::kRefused);
}

TEST(RtdeClient, UnknownOutputsAndInputsHeldByAnotherClientAreNamed) {
  FakeUrController fake;
  fake.SetInputInUse("speed_slider_fraction");
  RtdeClient c = Connect(fake);
  c.NegotiateProtocolVersion(2);
  std::string m;
  EXPECT_EQ(KindOf(
                [&] {
                  c.SetupOutputs({"timestamp", "actual_qq"}, 125.0);
                },
                &m),
            RtdeErrorKind::kNotFound);
  EXPECT_NE(m.find("actual_qq"), std::string::npos) << m;
  EXPECT_EQ(KindOf(
                [&] {
                  c.SetupInputs({"speed_slider_mask", "speed_slider_fraction"});
                },
                &m),
            RtdeErrorKind::kInUse);
  EXPECT_NE(m.find("speed_slider_fraction"), std::string::npos) << m;
  EXPECT_EQ(m.find("speed_slider_mask"), std::string::npos) << m;
  EXPECT_THROW(c.SetupOutputs({"timestamp"}, 0.0), std::invalid_argument);
  EXPECT_THROW(c.Start(), std::logic_error);  // no output recipe was accepted
}

TEST(RtdeClient, InputsSetTheControllersDigitalOutputs) {
  FakeUrController fake;
  RtdeClient c = Connect(fake);
  c.NegotiateProtocolVersion(2);
  const RtdeRecipe in = c.SetupInputs({"standard_digital_output_mask", "standard_digital_output"});
  c.SetupOutputs({"actual_digital_output_bits"}, 125.0);
  c.Start();
  c.SendInputs(in, {std::uint8_t{0b0101}, std::uint8_t{0b0100}});
  std::uint64_t bits = 0;
  for (int i = 0; i < 100 && bits != 0b0100; ++i) {
    const auto v = c.ReceiveOutputs(1.0);
    ASSERT_TRUE(v);
    bits = std::get<std::uint64_t>((*v)[0]);
  }
  EXPECT_EQ(bits, 0b0100u);
  EXPECT_THROW(c.SendInputs(in, {std::uint8_t{1}}), std::invalid_argument);
}

TEST(RtdeClient, ATimeoutQuotesTheControllersLastMessage) {
  FakeUrController fake;
  RtdeClient c = Connect(fake, 0.1);
  fake.QueueTextMessage("recipe storage full");
  fake.SetReplyDelay(0.3);
  std::string m;
  EXPECT_EQ(KindOf([&] { c.NegotiateProtocolVersion(2); }, &m), RtdeErrorKind::kTimeout);
  EXPECT_NE(m.find("recipe storage full"), std::string::npos) << m;
  fake.SetReplyDelay(0.0);
}

TEST(RtdeClient, TextMessagesOnTheWayAreKept) {
  FakeUrController fake;
  RtdeClient c = Connect(fake);
  fake.QueueTextMessage("joint 3 warm");
  c.NegotiateProtocolVersion(2);
  ASSERT_EQ(c.text_messages().size(), 1u);
  EXPECT_EQ(c.text_messages()[0].message, "joint 3 warm");
  EXPECT_EQ(c.text_messages()[0].level, RtdeMessageLevel::kError);
}

// Reads until the stream fails; the kind of the failure.
RtdeErrorKind FirstFailure(RtdeClient& c, std::string* message) {
  for (int i = 0; i < 200; ++i) {
    try {
      c.ReceiveOutputs(1.0);
    } catch (const RtdeError& e) {
      *message = e.what();
      return e.kind();
    }
  }
  ADD_FAILURE() << "the stream never failed";
  return RtdeErrorKind::kTimeout;
}

RtdeClient Streaming(const FakeUrController& fake) {
  RtdeClient c = Connect(fake);
  c.NegotiateProtocolVersion(2);
  c.SetupOutputs({"timestamp"}, 125.0);
  c.Start();
  EXPECT_TRUE(c.ReceiveOutputs(1.0));
  return c;
}

TEST(RtdeClient, GarbageIsMalformedAndTheClientStaysBroken) {
  FakeUrController fake;
  RtdeClient c = Streaming(fake);
  fake.SendGarbage({0x00, 0x01, 0xFF});
  std::string m;
  EXPECT_EQ(FirstFailure(c, &m), RtdeErrorKind::kMalformed) << m;
  // RTDE has no start marker to resynchronise on: the client says so until reconnected.
  EXPECT_EQ(KindOf([&] { c.ReceiveOutputs(0.1); }), RtdeErrorKind::kLinkDown);
}

TEST(RtdeClient, ACutLinkIsDown) {
  FakeUrController fake;
  RtdeClient c = Streaming(fake);
  fake.CutLink();
  std::string m;
  EXPECT_EQ(FirstFailure(c, &m), RtdeErrorKind::kLinkDown) << m;
}

}  // namespace
}  // namespace packbot::robot::ur
