#include "robot/drivers/epick/epick_registers.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "robot/drivers/epick/fake_epick.h"

namespace packbot::robot::epick {
namespace {

TEST(ModbusCrc16, MatchesAPublishedRobotiqFrame) {
  // Robotiq's activation-clear request: 09 10 03 E8 00 03 06 00 00 00 00 00 00, CRC 73 30.
  const std::uint8_t frame[] = {0x09, 0x10, 0x03, 0xE8, 0x00, 0x03, 0x06, 0, 0, 0, 0, 0, 0};
  const std::uint16_t crc = ModbusCrc16(frame, sizeof(frame));
  EXPECT_EQ(crc & 0xFF, 0x73);
  EXPECT_EQ(crc >> 8, 0x30);
  // And a status read: 09 03 07 D0 00 01, CRC 85 CF.
  const std::uint8_t read[] = {0x09, 0x03, 0x07, 0xD0, 0x00, 0x01};
  const std::uint16_t c2 = ModbusCrc16(read, sizeof(read));
  EXPECT_EQ(c2 & 0xFF, 0x85);
  EXPECT_EQ(c2 >> 8, 0xCF);
}

TEST(EpickRegisters, AGripRequestPacksTheManualsBytes) {
  EpickRequest r;
  r.regulate = true;
  r.max_pressure_kpa = -70.0;  // 30 kPa absolute
  r.min_pressure_kpa = -20.0;  // 80 kPa absolute
  r.timeout_s = 3.0;           // 30 units of 0.1 s
  const auto regs = EncodeRequest(r);
  EXPECT_EQ(regs[0], 0x0B00);  // rACT | rMOD = advanced | rGTO
  EXPECT_EQ(regs[1], 30);      // reserved, rPR
  EXPECT_EQ(regs[2], (30 << 8) | 80);  // rSP, rFR
}

TEST(EpickRegisters, BadRequestsAreRefused) {
  EpickRequest r;
  r.max_pressure_kpa = -120.0;
  EXPECT_THROW(EncodeRequest(r), std::invalid_argument);
  r.max_pressure_kpa = -30.0;
  r.min_pressure_kpa = -50.0;  // deeper than the maximum
  EXPECT_THROW(EncodeRequest(r), std::invalid_argument);
  r.min_pressure_kpa = -10.0;
  r.timeout_s = 30.0;
  EXPECT_THROW(EncodeRequest(r), std::invalid_argument);
}

TEST(EpickRegisters, StatusRoundTrips) {
  EpickStatus s;
  s.activated = true;
  s.mode = EpickMode::kAdvanced;
  s.regulating = true;
  s.activation = 3;
  s.object = EpickObject::kHeldAtMaximum;
  s.fault = 0x6;
  s.requested_pressure_kpa = -70.0;
  s.actual_pressure_kpa = -65.0;
  const EpickStatus b = DecodeStatus(EncodeStatus(s));
  EXPECT_TRUE(b.activated);
  EXPECT_EQ(b.mode, EpickMode::kAdvanced);
  EXPECT_TRUE(b.regulating);
  EXPECT_EQ(b.activation, 3);
  EXPECT_EQ(b.object, EpickObject::kHeldAtMaximum);
  EXPECT_EQ(b.fault, 0x6);
  EXPECT_DOUBLE_EQ(b.requested_pressure_kpa, -70.0);
  EXPECT_DOUBLE_EQ(b.actual_pressure_kpa, -65.0);
  // gSTA 3, gOBJ 2, gGTO, gMOD 1, gACT: 0b10111011.
  EXPECT_EQ(EncodeStatus(s)[0] >> 8, 0xBB);
  EXPECT_NE(std::string(EpickFaultDescription(0x6)).find("porous"), std::string::npos);
}

}  // namespace
}  // namespace packbot::robot::epick
