#include "robot/drivers/linear_actuator/fake_lac.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "robot/drivers/linear_actuator/lac_protocol.h"

namespace packbot::robot::linear_actuator {

FakeLac::FakeLac(double speed_per_s) : speed_per_s_(speed_per_s) {
  thread_ = std::thread([this] { Serve(); });
}

FakeLac::~FakeLac() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void FakeLac::SetObstacle(double position) {
  std::lock_guard<std::mutex> lock(mutex_);
  obstacle_ = position;
}
void FakeLac::DropNextResponses(int n) {
  std::lock_guard<std::mutex> lock(mutex_);
  drop_ = n;
}
void FakeLac::SendGarbageBeforeNextResponse(const std::vector<std::uint8_t>& bytes) {
  std::lock_guard<std::mutex> lock(mutex_);
  garbage_ = bytes;
}
void FakeLac::Hangup() {
  std::lock_guard<std::mutex> lock(mutex_);
  hung_up_ = true;
  pty_.Hangup();
}
double FakeLac::position() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return position_;
}
int FakeLac::set_position() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return target_;
}

void FakeLac::Serve() {
  using Clock = std::chrono::steady_clock;
  std::vector<std::uint8_t> pending;
  auto last = Clock::now();
  while (!stop_) {
    std::uint8_t buf[64];
    std::size_t n = 0;
    if (!hung_up_) {
      n = pty_.Read(buf, sizeof(buf), 0.002);
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    std::lock_guard<std::mutex> lock(mutex_);
    const auto now = Clock::now();
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    const double step = speed_per_s_ * speed_setting_ / 1023.0 * dt;
    position_ += std::clamp(target_ - position_, -step, step);
    position_ = std::min(position_, obstacle_);
    pending.insert(pending.end(), buf, buf + n);
    while (pending.size() >= 3) {
      const auto frame = DecodeLac(pending.data());
      if (!frame) {  // resynchronise on the next byte
        pending.erase(pending.begin());
        continue;
      }
      pending.erase(pending.begin(), pending.begin() + 3);
      int value = frame->value;
      switch (static_cast<LacCommand>(frame->code)) {
        case LacCommand::kSetPosition: target_ = value; break;
        case LacCommand::kSetSpeed: speed_setting_ = value; break;
        case LacCommand::kGetFeedback: value = static_cast<int>(std::lround(position_)); break;
        case LacCommand::kReset: target_ = 0; break;
        default: break;
      }
      if (drop_ > 0) {
        --drop_;
        continue;
      }
      std::vector<std::uint8_t> out = garbage_;
      garbage_.clear();
      const auto reply = EncodeLac(static_cast<LacCommand>(frame->code), value);
      out.insert(out.end(), reply.begin(), reply.end());
      if (!hung_up_) pty_.Write(out.data(), out.size());
    }
  }
}

}  // namespace packbot::robot::linear_actuator
