#include "robot/drivers/linear_actuator/linear_actuator.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace packbot::robot::linear_actuator {

LinearActuator::LinearActuator(std::unique_ptr<drivers::ByteStream> stream, const LinearActuatorOptions& options)
    : stream_(std::move(stream)), options_(options) {
  if (!stream_) throw std::invalid_argument("LinearActuator: no stream");
  if (!(options.stroke_m > 0.0)) throw std::invalid_argument("LinearActuatorOptions::stroke_m must be > 0");
  if (!(options.response_timeout_s > 0.0)) throw std::invalid_argument("LinearActuatorOptions::response_timeout_s must be > 0");
  if (options.retries < 0) throw std::invalid_argument("LinearActuatorOptions::retries must be >= 0");
}

int LinearActuator::Command(LacCommand command, int value) {
  using Clock = std::chrono::steady_clock;
  const auto bytes = EncodeLac(command, value);
  bool malformed = false;
  for (int attempt = 0; attempt <= options_.retries; ++attempt) {
    try {
      stream_->Flush();
      stream_->Write(bytes.data(), bytes.size());
    } catch (const std::runtime_error& e) {
      throw ActuatorError(std::string("linear actuator: link down: ") + e.what());
    }
    std::uint8_t reply[3];
    std::size_t got = 0;
    const auto deadline = Clock::now() + std::chrono::duration<double>(options_.response_timeout_s);
    while (got < 3) {
      const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
      if (left <= 0.0) break;
      try {
        got += stream_->Read(reply + got, 3 - got, left);
      } catch (const std::runtime_error& e) {
        throw ActuatorError(std::string("linear actuator: link down: ") + e.what());
      }
    }
    if (got < 3) continue;
    const auto frame = DecodeLac(reply);
    if (!frame || frame->code != static_cast<std::uint8_t>(command)) {
      malformed = true;
      continue;
    }
    return frame->value;
  }
  throw ActuatorError(malformed ? "linear actuator: the board answered out of step or with garbage "
                                  "(check the cable; reset the board)"
                                : "linear actuator: no answer (is the board powered and connected?)");
}

void LinearActuator::SetExtension(double extension_m) {
  const double f = std::clamp(extension_m / options_.stroke_m, 0.0, 1.0);
  Command(LacCommand::kSetPosition, static_cast<int>(std::lround(f * kLacMaxValue)));
}

double LinearActuator::Extension() {
  return Command(LacCommand::kGetFeedback, 0) * options_.stroke_m / kLacMaxValue;
}

void LinearActuator::SetSpeed(int value) { Command(LacCommand::kSetSpeed, value); }

StallDetector::StallDetector(double stall_time_s, double tolerance_m)
    : stall_time_s_(stall_time_s), tolerance_m_(tolerance_m) {
  if (!(stall_time_s > 0.0) || !(tolerance_m >= 0.0)) {
    throw std::invalid_argument("StallDetector: stall time must be > 0 and tolerance >= 0");
  }
}

bool StallDetector::Update(double t, double x) {
  if (!started_ || std::abs(x - anchor_position_m_) > tolerance_m_) {
    started_ = true;
    anchor_time_s_ = t;
    anchor_position_m_ = x;
    return false;
  }
  return t - anchor_time_s_ >= stall_time_s_;
}

void StallDetector::Reset() { started_ = false; }

}  // namespace packbot::robot::linear_actuator
