#pragma once
// Dynamixel Protocol 1.0, the bytes on the wire (the MX-64's protocol; ROBOTIS e-Manual,
// "Protocol 1.0"). An instruction packet is
//   0xFF 0xFF ID LENGTH INSTRUCTION PARAM_1 ... PARAM_N CHECKSUM,
// a status packet
//   0xFF 0xFF ID LENGTH ERROR PARAM_1 ... PARAM_N CHECKSUM,
// with LENGTH = N + 2 and CHECKSUM = ~(ID + LENGTH + INSTRUCTION/ERROR + PARAMs) & 0xFF.
// Multi-byte values are little-endian. ID 0xFE broadcasts (no status packet comes back).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace packbot::robot::dynamixel {

inline constexpr std::uint8_t kBroadcastId = 0xFE;
inline constexpr std::uint8_t kMaxId = 0xFD;

enum class Instruction : std::uint8_t {
  kPing = 0x01,
  kRead = 0x02,
  kWrite = 0x03,
  kRegWrite = 0x04,
  kAction = 0x05,
  kReset = 0x06,
  kSyncWrite = 0x83,
};

/// The ERROR byte of a status packet, bit by bit.
enum StatusError : std::uint8_t {
  kInputVoltageError = 1 << 0,
  kAngleLimitError = 1 << 1,
  kOverheatingError = 1 << 2,
  kRangeError = 1 << 3,
  kChecksumError = 1 << 4,
  kOverloadError = 1 << 5,
  kInstructionError = 1 << 6,
};

/// "overload, overheating" etc. for a non-zero error byte; "none" for 0.
std::string DescribeStatusError(std::uint8_t error);

/// The checksum of the bytes from ID to the last parameter.
std::uint8_t Checksum(const std::uint8_t* begin, const std::uint8_t* end);

/// The instruction packet. Throws std::invalid_argument for an ID above 0xFE or more
/// parameters than a packet holds (253).
std::vector<std::uint8_t> EncodeInstruction(std::uint8_t id, Instruction instruction,
                                            const std::vector<std::uint8_t>& params = {});

/// Convenience encoders. `data` is written from `address` on.
std::vector<std::uint8_t> EncodePing(std::uint8_t id);
std::vector<std::uint8_t> EncodeRead(std::uint8_t id, std::uint8_t address, std::uint8_t length);
std::vector<std::uint8_t> EncodeWrite(std::uint8_t id, std::uint8_t address, const std::vector<std::uint8_t>& data);
/// SYNC_WRITE (broadcast): the same `length` bytes at `address` of every listed servo. Throws
/// std::invalid_argument when a servo's data is not `length` bytes long.
struct SyncWriteEntry {
  std::uint8_t id = 0;
  std::vector<std::uint8_t> data;
};
std::vector<std::uint8_t> EncodeSyncWrite(std::uint8_t address, std::uint8_t length,
                                          const std::vector<SyncWriteEntry>& entries);

/// A decoded packet (instruction or status: `code` is the INSTRUCTION or ERROR byte).
struct Packet {
  std::uint8_t id = 0;
  std::uint8_t code = 0;
  std::vector<std::uint8_t> params;
};

/// The status packet a servo sends (the fake device's encoder).
std::vector<std::uint8_t> EncodeStatus(std::uint8_t id, std::uint8_t error, const std::vector<std::uint8_t>& params = {});

/// Incremental decoder of a byte stream: Feed bytes as they arrive, Next returns complete
/// packets in order. Bytes before a 0xFF 0xFF header are skipped (counted in
/// skipped_bytes()); a packet whose checksum does not match is dropped (counted in
/// checksum_failures()) and decoding resumes after its header, so garbage on the line costs
/// at most the packets it overlaps.
class PacketDecoder {
 public:
  void Feed(const std::uint8_t* data, std::size_t size);
  void Feed(const std::vector<std::uint8_t>& data) { Feed(data.data(), data.size()); }
  std::optional<Packet> Next();
  long skipped_bytes() const { return skipped_; }
  long checksum_failures() const { return checksum_failures_; }
  /// Bytes received but not yet decoded (a partial packet).
  std::size_t pending() const { return buffer_.size(); }
  void Clear() { buffer_.clear(); }

 private:
  std::vector<std::uint8_t> buffer_;
  long skipped_ = 0;
  long checksum_failures_ = 0;
};

/// Little-endian helpers for the control table's 2-byte fields.
inline std::vector<std::uint8_t> Word(std::uint16_t v) {
  return {static_cast<std::uint8_t>(v & 0xFF), static_cast<std::uint8_t>(v >> 8)};
}
inline std::uint16_t WordAt(const std::vector<std::uint8_t>& bytes, std::size_t at) {
  return static_cast<std::uint16_t>(bytes.at(at) | (bytes.at(at + 1) << 8));
}

}  // namespace packbot::robot::dynamixel
