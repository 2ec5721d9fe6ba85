#pragma once
// A Dynamixel Protocol 1.0 bus master: PING, READ, WRITE and SYNC_WRITE over a byte stream
// (a serial port, or a fake device's pseudo-terminal in tests), with a response timeout and
// retries. Every failure is an exception the caller can act on: a servo that does not answer,
// a corrupted answer, or a status packet with error bits (overload, overheating, ...).
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "robot/drivers/dynamixel/protocol1.h"
#include "robot/drivers/serial/byte_stream.h"

namespace packbot::robot::dynamixel {

enum class BusErrorKind {
  kTimeout,       // no (complete, valid) status packet within the timeout, after the retries
  kCorrupted,     // status packets arrived but failed their checksum or had the wrong shape
  kServoError,    // the servo answered with error bits set
  kLinkDown,      // the device went away (unplugged, closed)
};

const char* BusErrorKindName(BusErrorKind kind);

class BusError : public std::runtime_error {
 public:
  BusError(BusErrorKind kind, std::uint8_t id, std::uint8_t status_error, const std::string& message)
      : std::runtime_error(message), kind_(kind), id_(id), status_error_(status_error) {}
  BusErrorKind kind() const { return kind_; }
  std::uint8_t id() const { return id_; }
  /// The status packet's error byte (kServoError), else 0.
  std::uint8_t status_error() const { return status_error_; }

 private:
  BusErrorKind kind_;
  std::uint8_t id_;
  std::uint8_t status_error_;
};

struct BusOptions {
  /// How long to wait for a status packet (s, > 0).
  double response_timeout_s = 0.02;
  /// Extra attempts after a timeout or a corrupted answer (>= 0). Servo errors are not
  /// retried: the servo answered.
  int retries = 2;
};

class DynamixelBus {
 public:
  /// Takes the stream. Throws std::invalid_argument for bad options.
  explicit DynamixelBus(std::unique_ptr<drivers::ByteStream> stream, const BusOptions& options = {});

  /// Model number of servo `id` (PING, then a READ of the model number).
  std::uint16_t Ping(std::uint8_t id);
  /// `length` bytes of the control table from `address`.
  std::vector<std::uint8_t> Read(std::uint8_t id, std::uint8_t address, std::uint8_t length);
  std::uint16_t ReadWord(std::uint8_t id, std::uint8_t address);
  std::uint8_t ReadByte(std::uint8_t id, std::uint8_t address);
  /// Writes and waits for the status packet.
  void Write(std::uint8_t id, std::uint8_t address, const std::vector<std::uint8_t>& data);
  void WriteWord(std::uint8_t id, std::uint8_t address, std::uint16_t value);
  void WriteByte(std::uint8_t id, std::uint8_t address, std::uint8_t value);
  /// Broadcast: no status packet comes back, so nothing is checked beyond sending it.
  void SyncWrite(std::uint8_t address, std::uint8_t length, const std::vector<SyncWriteEntry>& entries);

  /// Status packets dropped for a bad checksum, and bytes skipped as garbage, so far.
  long checksum_failures() const { return decoder_.checksum_failures(); }
  long skipped_bytes() const { return decoder_.skipped_bytes(); }

 private:
  Packet Transact(std::uint8_t id, const std::vector<std::uint8_t>& request, std::size_t expected_params,
                  const char* what);
  std::unique_ptr<drivers::ByteStream> stream_;
  BusOptions options_;
  PacketDecoder decoder_;
};

}  // namespace packbot::robot::dynamixel
