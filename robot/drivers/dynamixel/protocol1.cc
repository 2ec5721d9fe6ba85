#include "robot/drivers/dynamixel/protocol1.h"

#include <stdexcept>

namespace packbot::robot::dynamixel {

std::string DescribeStatusError(std::uint8_t error) {
  if (error == 0) return "none";
  static const char* names[] = {"input voltage", "angle limit", "overheating", "range",
                                "checksum",      "overload",    "instruction", "bit 7"};
  std::string out;
  for (int b = 0; b < 8; ++b) {
    if (error & (1 << b)) out += (out.empty() ? "" : ", ") + std::string(names[b]);
  }
  return out;
}

std::uint8_t Checksum(const std::uint8_t* begin, const std::uint8_t* end) {
  unsigned sum = 0;
  for (const std::uint8_t* p = begin; p != end; ++p) sum += *p;
  return static_cast<std::uint8_t>(~sum & 0xFF);
}

namespace {

std::vector<std::uint8_t> Frame(std::uint8_t id, std::uint8_t code, const std::vector<std::uint8_t>& params) {
  if (params.size() > 253) {
    throw std::invalid_argument("dynamixel: a packet holds at most 253 parameters, got " +
                                std::to_string(params.size()));
  }
  std::vector<std::uint8_t> out = {0xFF, 0xFF, id, static_cast<std::uint8_t>(params.size() + 2), code};
  out.insert(out.end(), params.begin(), params.end());
  out.push_back(Checksum(out.data() + 2, out.data() + out.size()));
  return out;
}

}  // namespace

std::vector<std::uint8_t> EncodeInstruction(std::uint8_t id, Instruction instruction,
                                            const std::vector<std::uint8_t>& params) {
  if (id > kBroadcastId) {
    throw std::invalid_argument("dynamixel: id " + std::to_string(id) + " is out of range (0-253, 254 broadcast)");
  }
  return Frame(id, static_cast<std::uint8_t>(instruction), params);
}

std::vector<std::uint8_t> EncodePing(std::uint8_t id) { return EncodeInstruction(id, Instruction::kPing); }

std::vector<std::uint8_t> EncodeRead(std::uint8_t id, std::uint8_t address, std::uint8_t length) {
  return EncodeInstruction(id, Instruction::kRead, {address, length});
}

std::vector<std::uint8_t> EncodeWrite(std::uint8_t id, std::uint8_t address, const std::vector<std::uint8_t>& data) {
  std::vector<std::uint8_t> params = {address};
  params.insert(params.end(), data.begin(), data.end());
  return EncodeInstruction(id, Instruction::kWrite, params);
}

std::vector<std::uint8_t> EncodeSyncWrite(std::uint8_t address, std::uint8_t length,
                                          const std::vector<SyncWriteEntry>& entries) {
  std::vector<std::uint8_t> params = {address, length};
  for (const auto& e : entries) {
    if (e.data.size() != length) {
      throw std::invalid_argument("dynamixel: sync write to id " + std::to_string(e.id) + " has " +
                                  std::to_string(e.data.size()) + " bytes, the packet's length is " +
                                  std::to_string(length));
    }
    if (e.id > kMaxId) throw std::invalid_argument("dynamixel: sync write id " + std::to_string(e.id) + " is out of range");
    params.push_back(e.id);
    params.insert(params.end(), e.data.begin(), e.data.end());
  }
  return EncodeInstruction(kBroadcastId, Instruction::kSyncWrite, params);
}

std::vector<std::uint8_t> EncodeStatus(std::uint8_t id, std::uint8_t error, const std::vector<std::uint8_t>& params) {
  return Frame(id, error, params);
}

void PacketDecoder::Feed(const std::uint8_t* data, std::size_t size) { buffer_.insert(buffer_.end(), data, data + size); }

std::optional<Packet> PacketDecoder::Next() {
  for (;;) {
    // Drop everything before the first 0xFF 0xFF header (keeping a trailing 0xFF, which may
    // be the first half of one).
    std::size_t start = 0;
    while (start + 1 < buffer_.size() && !(buffer_[start] == 0xFF && buffer_[start + 1] == 0xFF)) ++start;
    if (start + 1 >= buffer_.size()) {
      const std::size_t keep = (!buffer_.empty() && buffer_.back() == 0xFF) ? 1 : 0;
      skipped_ += static_cast<long>(buffer_.size() - keep);
      buffer_.erase(buffer_.begin(), buffer_.end() - static_cast<long>(keep));
      return std::nullopt;
    }
    skipped_ += static_cast<long>(start);
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<long>(start));
    // A third 0xFF is not a valid id after the header: skip one byte (0xFF 0xFF 0xFF ...).
    if (buffer_.size() >= 3 && buffer_[2] == 0xFF) {
      ++skipped_;
      buffer_.erase(buffer_.begin());
      continue;
    }
    if (buffer_.size() < 4) return std::nullopt;
    const std::size_t length = buffer_[3];
    if (length < 2) {
      // Not a packet: drop the header and look again.
      skipped_ += 2;
      buffer_.erase(buffer_.begin(), buffer_.begin() + 2);
      continue;
    }
    const std::size_t total = 4 + length;
    if (buffer_.size() < total) return std::nullopt;
    const std::uint8_t expected = Checksum(buffer_.data() + 2, buffer_.data() + total - 1);
    if (expected != buffer_[total - 1]) {
      ++checksum_failures_;
      skipped_ += 2;
      buffer_.erase(buffer_.begin(), buffer_.begin() + 2);
      continue;
    }
    Packet p;
    p.id = buffer_[2];
    p.code = buffer_[4];
    p.params.assign(buffer_.begin() + 5, buffer_.begin() + static_cast<long>(total) - 1);
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<long>(total));
    return p;
  }
}

}  // namespace packbot::robot::dynamixel
