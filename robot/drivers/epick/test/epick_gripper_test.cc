#include "robot/drivers/epick/epick_gripper.h"

#include <gtest/gtest.h>

#include <functional>
#include <memory>

#include "robot/drivers/epick/fake_epick.h"
#include "robot/drivers/epick/modbus_rtu_link.h"

namespace packbot::robot::epick {
namespace {

std::unique_ptr<EpickGripper> Open(const FakeEpick& fake, int retries = 2) {
  EpickOptions o;
  o.retries = retries;
  return std::make_unique<EpickGripper>(std::make_unique<ModbusRtuLink>(fake.slave_path()), o);
}

EpickErrorKind KindOf(const std::function<void()>& f, std::string* message = nullptr) {
  try {
    f();
  } catch (const EpickError& e) {
    if (message) *message = e.what();
    return e.kind();
  }
  ADD_FAILURE() << "no EpickError";
  return EpickErrorKind::kTimeout;
}

GripRequest Quick() {
  GripRequest g;
  g.max_pressure_kpa = -70.0;
  g.min_pressure_kpa = -20.0;
  g.timeout_s = 0.4;
  return g;
}

TEST(EpickGripper, ActivatesGripsASealedObjectAndReleasesIt) {
  FakeEpick fake;
  auto g = Open(fake);
  g->Activate();
  const EpickStatus s = g->Status();
  EXPECT_TRUE(s.activated);
  EXPECT_EQ(s.activation, 3);
  fake.SetSurface(FakeSurface::kSealed);
  EXPECT_EQ(g->Grip(Quick()), GripOutcome::kHeldAtMaximum);
  EXPECT_TRUE(g->Holding());
  EXPECT_NEAR(fake.pressure_kpa(), -70.0, 1.0);
  g->Release();
  EXPECT_NEAR(fake.pressure_kpa(), 0.0, 5.0);
  EXPECT_FALSE(g->Holding());
}

TEST(EpickGripper, ALeakySealHoldsAtTheMinimumAndNothingIsNoObject) {
  FakeEpick fake;
  auto g = Open(fake);
  g->Activate();
  fake.SetSurface(FakeSurface::kLeaky);
  EXPECT_EQ(g->Grip(Quick()), GripOutcome::kHeldAtMinimum);
  g->Release();
  fake.SetSurface(FakeSurface::kNone);
  EXPECT_EQ(g->Grip(Quick()), GripOutcome::kNoObject);
}

TEST(EpickGripper, ADroppedObjectIsNoLongerHeld) {
  FakeEpick fake;
  auto g = Open(fake);
  g->Activate();
  fake.SetSurface(FakeSurface::kSealed);
  ASSERT_EQ(g->Grip(Quick()), GripOutcome::kHeldAtMaximum);
  fake.DropObject();
  bool holding = true;
  for (int i = 0; i < 100 && holding; ++i) holding = g->Holding();
  EXPECT_FALSE(holding);
}

TEST(EpickGripper, APorousSurfaceIsAFaultWithAdvice) {
  FakeEpick fake;
  auto g = Open(fake);
  g->Activate();
  fake.SetSurface(FakeSurface::kPorous);
  std::string m;
  EXPECT_EQ(KindOf([&] { g->Grip(Quick()); }, &m), EpickErrorKind::kFault);
  EXPECT_NE(m.find("porous"), std::string::npos) << m;
}

TEST(EpickGripper, AnInjectedFaultCodeIsReported) {
  FakeEpick fake;
  auto g = Open(fake);
  g->Activate();
  fake.SetFault(0xA);
  std::string m;
  try {
    g->Grip(Quick());
    FAIL() << "no fault";
  } catch (const EpickError& e) {
    EXPECT_EQ(e.kind(), EpickErrorKind::kFault);
    EXPECT_EQ(e.fault(), 0xA);
    EXPECT_NE(std::string(e.what()).find("24 V"), std::string::npos) << e.what();
  }
}

TEST(EpickGripper, CorruptedAndLostAnswersAreRetriedThenReported) {
  FakeEpick fake;
  auto g = Open(fake, 2);
  g->Activate();
  fake.CorruptNextResponses(2);
  EXPECT_TRUE(g->Status().activated);  // third attempt
  fake.DropNextResponses(1);
  EXPECT_TRUE(g->Status().activated);
  fake.CorruptNextResponses(5);
  std::string m;
  EXPECT_EQ(KindOf([&] { g->Status(); }, &m), EpickErrorKind::kCommunication);
  EXPECT_NE(m.find("3 attempt"), std::string::npos) << m;
}

TEST(EpickGripper, ASlowGripperTimesOutAsCommunication) {
  FakeEpick fake;
  auto g = Open(fake, 0);
  g->Activate();
  fake.SetResponseDelay(0.4);  // over the link's 0.2 s response timeout
  EXPECT_EQ(KindOf([&] { g->Status(); }), EpickErrorKind::kCommunication);
}

TEST(EpickGripper, AHangUpIsReported) {
  FakeEpick fake;
  auto g = Open(fake, 1);
  g->Activate();
  fake.Hangup();
  std::string m;
  EXPECT_EQ(KindOf([&] { g->Status(); }, &m), EpickErrorKind::kCommunication);
  EXPECT_NE(m.find("link down"), std::string::npos) << m;  // not a mere timeout
}

TEST(EpickGripper, ARetriedGripGetsItsOwnVerdict) {
  FakeEpick fake;
  auto g = Open(fake);
  g->Activate();
  fake.SetSurface(FakeSurface::kNone);
  EXPECT_EQ(g->Grip(Quick()), GripOutcome::kNoObject);
  fake.SetSurface(FakeSurface::kSealed);                     // the item is under the cup now
  EXPECT_EQ(g->Grip(Quick()), GripOutcome::kHeldAtMaximum);  // the same request, a new grip
}

TEST(EpickGripper, NothingIsSentForABadRequestOrBeforeActivation) {
  FakeEpick fake;
  auto g = Open(fake);
  EXPECT_EQ(KindOf([&] { g->Grip(Quick()); }), EpickErrorKind::kNotActivated);
  g->Activate();
  const long frames = fake.frames_received();
  GripRequest bad = Quick();
  bad.max_pressure_kpa = -150.0;
  EXPECT_THROW(g->Grip(bad), std::invalid_argument);
  bad.max_pressure_kpa = 10.0;
  EXPECT_THROW(g->Grip(bad), std::invalid_argument);
  EXPECT_EQ(fake.frames_received(), frames);
}

TEST(ModbusRtuLink, AMissingPortNamesItsPath) {
  try {
    ModbusRtuLink link("/dev/does-not-exist-epick");
    FAIL() << "opened a missing port";
  } catch (const ModbusError& e) {
    EXPECT_EQ(e.kind(), ModbusErrorKind::kLinkDown);
    EXPECT_NE(std::string(e.what()).find("/dev/does-not-exist-epick"), std::string::npos)
        << e.what();
  }
  ModbusRtuOptions o;
  o.slave_id = 0;
  EXPECT_THROW(ModbusRtuLink("/dev/null", o), std::invalid_argument);
}

}  // namespace
}  // namespace packbot::robot::epick
