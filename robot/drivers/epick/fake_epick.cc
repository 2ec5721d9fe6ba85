#include "robot/drivers/epick/fake_epick.h"

#include <algorithm>
#include <cmath>

#include "robot/drivers/epick/epick_registers.h"

namespace packbot::robot::epick {

std::uint16_t ModbusCrc16(const std::uint8_t* data, std::size_t size) {
  std::uint16_t crc = 0xFFFF;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int b = 0; b < 8; ++b)
      crc = (crc & 1) ? static_cast<std::uint16_t>((crc >> 1) ^ 0xA001) : crc >> 1;
  }
  return crc;
}

namespace {
constexpr double kRateKpaPerS = 400.0;
constexpr double kActivationS = 0.1;
}  // namespace

FakeEpick::FakeEpick(int slave_id) : slave_id_(slave_id) {
  thread_ = std::thread([this] { Serve(); });
}

FakeEpick::~FakeEpick() {
  stop_ = true;
  thread_.join();
}

void FakeEpick::SetSurface(FakeSurface s) {
  std::lock_guard<std::mutex> lock(mutex_);
  surface_ = s;
}
void FakeEpick::DropObject() {
  std::lock_guard<std::mutex> lock(mutex_);
  surface_ = FakeSurface::kNone;
}
void FakeEpick::CorruptNextResponses(int n) {
  std::lock_guard<std::mutex> lock(mutex_);
  corrupt_ = n;
}
void FakeEpick::DropNextResponses(int n) {
  std::lock_guard<std::mutex> lock(mutex_);
  drop_ = n;
}
void FakeEpick::SetResponseDelay(double s) {
  std::lock_guard<std::mutex> lock(mutex_);
  delay_s_ = s;
}
void FakeEpick::SetFault(std::uint8_t code) {
  std::lock_guard<std::mutex> lock(mutex_);
  injected_fault_ = code & 0x0F;
}
void FakeEpick::Hangup() { hang_up_requested_ = true; }  // the serve thread closes the link
std::vector<std::uint16_t> FakeEpick::action_registers() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return action_;
}
double FakeEpick::pressure_kpa() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return pressure_abs_kpa_ - kAtmosphereKpa;
}

void FakeEpick::Step(double dt) {
  const std::uint8_t action = static_cast<std::uint8_t>(action_[0] >> 8);
  const bool act = action & 1, go = (action >> 3) & 1;
  const double want = action_[1] & 0xFF;             // rPR, absolute kPa
  const double timeout_s = (action_[2] >> 8) * 0.1;  // rSP
  const double min_abs = action_[2] & 0xFF;          // rFR
  if (!act) {
    activated_ = false;
    activation_left_s_ = 0.0;
    object_ = 0;
    fault_ = 0;
  } else if (!was_act_) {
    activation_left_s_ = kActivationS;
  }
  was_act_ = act;
  if (act && !activated_) {
    activation_left_s_ -= dt;
    if (activation_left_s_ <= 0.0) activated_ = true;
  }
  // The vacuum: towards the request, no deeper than the surface lets it.
  double floor_abs = 100.0;
  if (surface_ == FakeSurface::kSealed)
    floor_abs = 0.0;
  else if (surface_ == FakeSurface::kLeaky)
    floor_abs = 60.0;
  else if (surface_ == FakeSurface::kPorous)
    floor_abs = 95.0;
  const bool gripping = activated_ && go && want < 100.0;
  const double target = gripping ? std::max(want, floor_abs) : 100.0;
  const double before = pressure_abs_kpa_;
  const double step = kRateKpaPerS * dt;
  pressure_abs_kpa_ += std::clamp(target - pressure_abs_kpa_, -step, step);
  if (!gripping) {
    regulate_time_s_ = 0.0;
    if (activated_ && go && std::abs(pressure_abs_kpa_ - 100.0) < 1.0) object_ = 3;  // released
    return;
  }
  regulate_time_s_ += dt;
  stable_time_s_ = std::abs(pressure_abs_kpa_ - before) < 1e-9 ? stable_time_s_ + dt : 0.0;
  if (std::abs(pressure_abs_kpa_ - want) < 0.5) {
    object_ = 2;
  } else if (pressure_abs_kpa_ <= min_abs && stable_time_s_ >= 0.05) {
    object_ = 1;
  } else if (object_ == 1 || object_ == 2) {
    if (pressure_abs_kpa_ > min_abs) object_ = 3;  // lost
  } else if (timeout_s > 0.0 && regulate_time_s_ >= timeout_s) {
    object_ = 3;
    if (surface_ == FakeSurface::kPorous) fault_ = 0x6;
  } else if (object_ != 3) {
    object_ = 0;
  }
}

void FakeEpick::Send(std::vector<std::uint8_t> pdu) {
  bool corrupt = false;
  double delay;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (drop_ > 0) {
      --drop_;
      return;
    }
    if (corrupt_ > 0) {
      --corrupt_;
      corrupt = true;
    }
    delay = delay_s_;
  }
  const std::uint16_t crc = ModbusCrc16(pdu.data(), pdu.size());
  pdu.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  pdu.push_back(static_cast<std::uint8_t>(crc >> 8));
  if (corrupt) pdu.back() ^= 0x5A;
  if (delay > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(delay));
  try {
    pty_.Write(pdu.data(), pdu.size());
  } catch (const std::exception&) {
    // The link is gone: a real device's answer is lost the same way.
  }
}

void FakeEpick::HandleFrame(const std::vector<std::uint8_t>& f) {
  if (f.size() < 4) return;
  const std::uint16_t crc = ModbusCrc16(f.data(), f.size() - 2);
  if ((crc & 0xFF) != f[f.size() - 2] || (crc >> 8) != f[f.size() - 1])
    return;  // no answer to a bad frame
  ++frames_;
  if (f[0] != slave_id_) return;
  const std::uint8_t fc = f[1];
  auto exception = [&](std::uint8_t code) {
    Send({f[0], static_cast<std::uint8_t>(fc | 0x80), code});
  };
  if (f.size() < 8) return exception(0x03);
  const std::uint16_t start = static_cast<std::uint16_t>((f[2] << 8) | f[3]);
  const std::uint16_t count = static_cast<std::uint16_t>((f[4] << 8) | f[5]);
  if (fc == 0x10) {
    if (f.size() < 9 || f[6] != 2 * count || f.size() != 9u + f[6]) return exception(0x03);
    if (start < kActionRegister || start + count > kActionRegister + 8 || count == 0)
      return exception(0x02);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const std::vector<std::uint16_t> before = action_;
      for (int i = 0; i < count; ++i)
        action_[start - kActionRegister + i] =
            static_cast<std::uint16_t>((f[7 + 2 * i] << 8) | f[8 + 2 * i]);
      // A new grip (rGTO rising, or other pressures or timeout) starts a new verdict; the
      // same request written again does not.
      const bool go_before = (before[0] >> 11) & 1, go_now = (action_[0] >> 11) & 1;
      if ((go_now && !go_before) || action_[1] != before[1] || action_[2] != before[2]) {
        object_ = 0;
        fault_ = 0;
        regulate_time_s_ = 0.0;
        stable_time_s_ = 0.0;
      }
      Step(0.0);  // the gripper takes the request at once (gGTO, gPR echo)
    }
    return Send({f[0], fc, f[2], f[3], f[4], f[5]});
  }
  if (fc == 0x04 || fc == 0x03) {
    if (f.size() != 8) return exception(0x03);
    if (start < kStatusRegister || start + count > kStatusRegister + 8 || count == 0)
      return exception(0x02);
    std::vector<std::uint16_t> regs(8, 0);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      EpickStatus s;
      const std::uint8_t action = static_cast<std::uint8_t>(action_[0] >> 8);
      s.activated = action & 1;
      s.mode = static_cast<EpickMode>((action >> 1) & 3);
      s.regulating = (action >> 3) & 1;
      s.activation = activated_ ? 3 : 0;
      s.object = static_cast<EpickObject>(object_ & 3);
      s.fault = injected_fault_ != 0 ? injected_fault_ : fault_;
      s.requested_pressure_kpa = (action_[1] & 0xFF) - kAtmosphereKpa;
      s.actual_pressure_kpa = pressure_abs_kpa_ - kAtmosphereKpa;
      const std::array<std::uint16_t, 3> st = EncodeStatus(s);
      std::copy(st.begin(), st.end(), regs.begin());
    }
    std::vector<std::uint8_t> pdu = {f[0], fc, static_cast<std::uint8_t>(2 * count)};
    for (int i = 0; i < count; ++i) {
      const std::uint16_t r = regs[start - kStatusRegister + i];
      pdu.push_back(static_cast<std::uint8_t>(r >> 8));
      pdu.push_back(static_cast<std::uint8_t>(r & 0xFF));
    }
    return Send(pdu);
  }
  exception(0x01);
}

void FakeEpick::Serve() {
  std::vector<std::uint8_t> frame;
  Clock::time_point last = Clock::now();
  while (!stop_) {
    if (hang_up_requested_ && !hung_up_) {
      pty_.Hangup();
      hung_up_ = true;
    }
    if (hung_up_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      continue;
    }
    std::uint8_t buf[512];
    std::size_t n = 0;
    try {
      n = pty_.Read(buf, sizeof(buf), 0.003);
    } catch (const std::exception&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const Clock::time_point now = Clock::now();
      Step(std::chrono::duration<double>(now - last).count());
      last = now;
    }
    if (n > 0) {
      frame.insert(frame.end(), buf, buf + n);
      continue;
    }
    if (!frame.empty()) {  // a silent interval ends the frame
      HandleFrame(frame);
      frame.clear();
    }
  }
}

}  // namespace packbot::robot::epick
