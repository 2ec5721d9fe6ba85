#include "robot/drivers/dynamixel/fake_dynamixel.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "robot/drivers/dynamixel/mx64.h"

namespace packbot::robot::dynamixel {
namespace {

std::vector<std::uint8_t> DefaultTable(std::uint8_t id) {
  std::vector<std::uint8_t> t(mx64::kTableSize, 0);
  auto word = [&](std::uint8_t a, std::uint16_t v) {
    t[a] = static_cast<std::uint8_t>(v & 0xFF);
    t[a + 1] = static_cast<std::uint8_t>(v >> 8);
  };
  word(mx64::kAddrModelNumber, mx64::kModelNumber);
  t[mx64::kAddrFirmware] = 36;
  t[mx64::kAddrId] = id;
  t[mx64::kAddrBaudRate] = 1;  // 1 Mbps
  t[mx64::kAddrReturnDelay] = 250;
  word(mx64::kAddrCcwAngleLimit, 4095);
  t[mx64::kAddrTemperatureLimit] = 80;
  t[mx64::kAddrMinVoltage] = 60;
  t[mx64::kAddrMaxVoltage] = 160;
  word(mx64::kAddrMaxTorque, 1023);
  t[mx64::kAddrStatusReturnLevel] = 2;
  t[mx64::kAddrAlarmLed] = 36;
  t[mx64::kAddrShutdown] = 36;
  t[mx64::kAddrPGain] = 32;
  word(mx64::kAddrGoalPosition, 2048);
  word(mx64::kAddrTorqueLimit, 1023);
  word(mx64::kAddrPresentPosition, 2048);
  t[mx64::kAddrPresentVoltage] = 120;
  t[mx64::kAddrPresentTemperature] = 32;
  word(mx64::kAddrPunch, 32);
  return t;
}

}  // namespace

FakeDynamixelBus::FakeDynamixelBus(const std::vector<std::uint8_t>& ids) {
  for (std::uint8_t id : ids) servos_[id].table = DefaultTable(id);
  thread_ = std::thread([this] { Serve(); });
}

FakeDynamixelBus::~FakeDynamixelBus() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void FakeDynamixelBus::CorruptNextResponses(int n) {
  std::lock_guard<std::mutex> lock(mutex_);
  corrupt_ = n;
}
void FakeDynamixelBus::DropNextResponses(int n) {
  std::lock_guard<std::mutex> lock(mutex_);
  drop_ = n;
}
void FakeDynamixelBus::SendGarbageBeforeNextResponse(const std::vector<std::uint8_t>& bytes) {
  std::lock_guard<std::mutex> lock(mutex_);
  garbage_ = bytes;
}
void FakeDynamixelBus::SetResponseDelay(double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  delay_s_ = seconds;
}
void FakeDynamixelBus::SetErrorBits(std::uint8_t id, std::uint8_t bits) {
  std::lock_guard<std::mutex> lock(mutex_);
  Servo& s = servos_.at(id);
  s.error_bits = bits;
  if (bits & kOverloadError) s.table[mx64::kAddrTorqueEnable] = 0;
}
void FakeDynamixelBus::SetJammed(std::uint8_t id, bool jammed) {
  std::lock_guard<std::mutex> lock(mutex_);
  servos_.at(id).jammed = jammed;
}
void FakeDynamixelBus::Hangup() {
  std::lock_guard<std::mutex> lock(mutex_);
  hung_up_ = true;
  pty_.Hangup();
}

std::vector<std::uint8_t> FakeDynamixelBus::Table(std::uint8_t id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return servos_.at(id).table;
}

void FakeDynamixelBus::Step(double dt) {
  for (auto& [id, s] : servos_) {
    auto& t = s.table;
    const double goal = t[mx64::kAddrGoalPosition] | (t[mx64::kAddrGoalPosition + 1] << 8);
    const int speed_units = (t[mx64::kAddrMovingSpeed] | (t[mx64::kAddrMovingSpeed + 1] << 8)) & 0x3FF;
    // 0 means the maximum speed (about 63 rpm at 12 V for the MX-64).
    const double rpm = speed_units == 0 ? 63.0 : std::min(63.0, speed_units * 0.114);
    const double max_step = rpm / 60.0 * mx64::kPositionTicks * dt;
    double moved = 0.0;
    if (t[mx64::kAddrTorqueEnable] && !s.jammed) {
      const double d = std::clamp(goal - s.position_ticks, -max_step, max_step);
      s.position_ticks += d;
      moved = d;
    }
    const auto pos = static_cast<std::uint16_t>(std::lround(s.position_ticks));
    t[mx64::kAddrPresentPosition] = static_cast<std::uint8_t>(pos & 0xFF);
    t[mx64::kAddrPresentPosition + 1] = static_cast<std::uint8_t>(pos >> 8);
    const int spd = dt > 0 ? static_cast<int>(std::min(1023.0, std::abs(moved) / dt / mx64::kPositionTicks * 60.0 / 0.114)) : 0;
    const int speed_field = spd | (moved < 0 ? 1024 : 0);
    t[mx64::kAddrPresentSpeed] = static_cast<std::uint8_t>(speed_field & 0xFF);
    t[mx64::kAddrPresentSpeed + 1] = static_cast<std::uint8_t>(speed_field >> 8);
    // A jammed servo with torque on pushes at its torque limit.
    const int load = (s.jammed && t[mx64::kAddrTorqueEnable] && std::abs(goal - s.position_ticks) > 1.0)
                         ? (t[mx64::kAddrTorqueLimit] | ((t[mx64::kAddrTorqueLimit + 1] & 0x3) << 8))
                         : 0;
    t[mx64::kAddrPresentLoad] = static_cast<std::uint8_t>(load & 0xFF);
    t[mx64::kAddrPresentLoad + 1] = static_cast<std::uint8_t>(load >> 8);
    t[mx64::kAddrMoving] = std::abs(goal - s.position_ticks) > 0.5 && t[mx64::kAddrTorqueEnable] && !s.jammed;
  }
}

void FakeDynamixelBus::Respond(std::uint8_t id, const std::vector<std::uint8_t>& params) {
  // Called with the mutex held.
  if (drop_ > 0) {
    --drop_;
    return;
  }
  std::vector<std::uint8_t> out = garbage_;
  garbage_.clear();
  auto status = EncodeStatus(id, servos_.at(id).error_bits, params);
  if (corrupt_ > 0) {
    --corrupt_;
    status.back() ^= 0x5A;
  }
  out.insert(out.end(), status.begin(), status.end());
  if (delay_s_ > 0) std::this_thread::sleep_for(std::chrono::duration<double>(delay_s_));
  pty_.Write(out.data(), out.size());
}

void FakeDynamixelBus::Handle(const Packet& p) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++packets_;
  const auto instruction = static_cast<Instruction>(p.code);
  if (p.id == kBroadcastId) {
    if (instruction == Instruction::kSyncWrite && p.params.size() >= 2) {
      const std::uint8_t address = p.params[0], length = p.params[1];
      for (std::size_t k = 2; k + 1 + length <= p.params.size(); k += 1 + length) {
        auto it = servos_.find(p.params[k]);
        if (it == servos_.end() || address + length > mx64::kTableSize) continue;
        std::copy(p.params.begin() + static_cast<long>(k) + 1, p.params.begin() + static_cast<long>(k) + 1 + length,
                  it->second.table.begin() + address);
      }
    }
    return;  // broadcasts are never answered
  }
  auto it = servos_.find(p.id);
  if (it == servos_.end()) return;  // nobody at this id
  Servo& s = it->second;
  // An answer with an extra error bit for this packet only (a bad range or instruction).
  auto refuse = [&](std::uint8_t bit) {
    const std::uint8_t bits = s.error_bits;
    s.error_bits |= bit;
    Respond(p.id, {});
    s.error_bits = bits;
  };
  switch (instruction) {
    case Instruction::kPing: Respond(p.id, {}); break;
    case Instruction::kRead: {
      if (p.params.size() != 2 || p.params[0] + p.params[1] > mx64::kTableSize) {
        refuse(kRangeError);
        break;
      }
      Respond(p.id, std::vector<std::uint8_t>(s.table.begin() + p.params[0], s.table.begin() + p.params[0] + p.params[1]));
      break;
    }
    case Instruction::kWrite: {
      if (p.params.empty() || p.params[0] + p.params.size() - 1 > mx64::kTableSize) {
        refuse(kRangeError);
        break;
      }
      // An overloaded servo refuses torque until the error is cleared.
      const std::uint8_t address = p.params[0];
      const bool enabling_torque = address <= mx64::kAddrTorqueEnable &&
                                   address + p.params.size() - 1 > mx64::kAddrTorqueEnable &&
                                   p.params[1 + mx64::kAddrTorqueEnable - address] != 0;
      if (!(enabling_torque && (s.error_bits & kOverloadError))) {
        std::copy(p.params.begin() + 1, p.params.end(), s.table.begin() + address);
      }
      Respond(p.id, {});
      break;
    }
    default: refuse(kInstructionError); break;
  }
}

void FakeDynamixelBus::Serve() {
  using Clock = std::chrono::steady_clock;
  PacketDecoder decoder;
  auto last = Clock::now();
  while (!stop_) {
    std::uint8_t buf[256];
    std::size_t n = 0;
    if (!hung_up_) {
      try {
        n = pty_.Read(buf, sizeof(buf), 0.002);
      } catch (const std::exception&) {
        n = 0;
      }
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    const auto now = Clock::now();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      Step(std::chrono::duration<double>(now - last).count());
    }
    last = now;
    if (n == 0) continue;
    decoder.Feed(buf, n);
    while (auto p = decoder.Next()) Handle(*p);
  }
}

}  // namespace packbot::robot::dynamixel
