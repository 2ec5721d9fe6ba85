#include "robot/drivers/dynamixel/dynamixel_bus.h"

#include <chrono>

#include "robot/drivers/dynamixel/mx64.h"

namespace packbot::robot::dynamixel {

const char* BusErrorKindName(BusErrorKind kind) {
  switch (kind) {
    case BusErrorKind::kTimeout: return "timeout";
    case BusErrorKind::kCorrupted: return "corrupted";
    case BusErrorKind::kServoError: return "servo error";
    case BusErrorKind::kLinkDown: return "link down";
  }
  return "?";
}

DynamixelBus::DynamixelBus(std::unique_ptr<drivers::ByteStream> stream, const BusOptions& options)
    : stream_(std::move(stream)), options_(options) {
  if (!stream_) throw std::invalid_argument("DynamixelBus: no stream");
  if (!(options.response_timeout_s > 0.0)) throw std::invalid_argument("BusOptions::response_timeout_s must be > 0");
  if (options.retries < 0) throw std::invalid_argument("BusOptions::retries must be >= 0");
}

Packet DynamixelBus::Transact(std::uint8_t id, const std::vector<std::uint8_t>& request, std::size_t expected_params,
                              const char* what) {
  using Clock = std::chrono::steady_clock;
  const std::string who = std::string(what) + " of servo " + std::to_string(id);
  bool saw_corruption = false;
  for (int attempt = 0; attempt <= options_.retries; ++attempt) {
    const long bad_before = decoder_.checksum_failures();
    decoder_.Clear();
    try {
      stream_->Flush();
      stream_->Write(request.data(), request.size());
    } catch (const std::runtime_error& e) {
      throw BusError(BusErrorKind::kLinkDown, id, 0, who + ": " + e.what());
    }
    const auto deadline = Clock::now() + std::chrono::duration<double>(options_.response_timeout_s);
    for (;;) {
      std::optional<Packet> p;
      while ((p = decoder_.Next())) {
        if (p->id != id) continue;  // another servo's late answer, or our own echo on a half-duplex line
        if (p->params.size() != expected_params) {
          saw_corruption = true;
          continue;
        }
        if (p->code != 0) {
          throw BusError(BusErrorKind::kServoError, id, p->code,
                         who + ": the servo reports " + DescribeStatusError(p->code) +
                             (p->code & kOverloadError ? " (it has turned its torque off; clear the jam, then "
                                                         "re-enable torque)"
                                                       : ""));
        }
        return *p;
      }
      if (decoder_.checksum_failures() > bad_before) saw_corruption = true;
      const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
      if (left <= 0.0) break;
      std::uint8_t buf[256];
      std::size_t n = 0;
      try {
        n = stream_->Read(buf, sizeof(buf), left);
      } catch (const std::runtime_error& e) {
        throw BusError(BusErrorKind::kLinkDown, id, 0, who + ": " + e.what());
      }
      decoder_.Feed(buf, n);
    }
  }
  const std::string tries = std::to_string(options_.retries + 1) + " attempt(s) of " +
                            std::to_string(static_cast<int>(options_.response_timeout_s * 1e3)) + " ms";
  if (saw_corruption) {
    throw BusError(BusErrorKind::kCorrupted, id, 0,
                   who + ": only corrupted answers in " + tries + " (check the cable, termination and baud rate)");
  }
  throw BusError(BusErrorKind::kTimeout, id, 0,
                 who + ": no answer in " + tries + " (is it powered, on this bus, at this id and baud rate?)");
}

std::uint16_t DynamixelBus::Ping(std::uint8_t id) {
  Transact(id, EncodePing(id), 0, "ping");
  return ReadWord(id, mx64::kAddrModelNumber);
}

std::vector<std::uint8_t> DynamixelBus::Read(std::uint8_t id, std::uint8_t address, std::uint8_t length) {
  return Transact(id, EncodeRead(id, address, length), length, "read").params;
}

std::uint16_t DynamixelBus::ReadWord(std::uint8_t id, std::uint8_t address) { return WordAt(Read(id, address, 2), 0); }

std::uint8_t DynamixelBus::ReadByte(std::uint8_t id, std::uint8_t address) { return Read(id, address, 1).at(0); }

void DynamixelBus::Write(std::uint8_t id, std::uint8_t address, const std::vector<std::uint8_t>& data) {
  Transact(id, EncodeWrite(id, address, data), 0, "write");
}

void DynamixelBus::WriteWord(std::uint8_t id, std::uint8_t address, std::uint16_t value) {
  Write(id, address, Word(value));
}

void DynamixelBus::WriteByte(std::uint8_t id, std::uint8_t address, std::uint8_t value) { Write(id, address, {value}); }

void DynamixelBus::SyncWrite(std::uint8_t address, std::uint8_t length, const std::vector<SyncWriteEntry>& entries) {
  const auto packet = EncodeSyncWrite(address, length, entries);
  try {
    stream_->Write(packet.data(), packet.size());
  } catch (const std::runtime_error& e) {
    throw BusError(BusErrorKind::kLinkDown, kBroadcastId, 0, std::string("sync write: ") + e.what());
  }
}

}  // namespace packbot::robot::dynamixel
