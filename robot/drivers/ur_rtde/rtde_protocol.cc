#include "robot/drivers/ur_rtde/rtde_protocol.h"

#include <bit>
#include <cstring>

namespace packbot::robot::ur {
namespace {

struct TypeInfo {
  RtdeType type;
  const char* name;
  std::size_t size;
};
constexpr TypeInfo kTypes[] = {
    {RtdeType::kBool, "BOOL", 1},          {RtdeType::kUint8, "UINT8", 1},
    {RtdeType::kUint32, "UINT32", 4},      {RtdeType::kUint64, "UINT64", 8},
    {RtdeType::kInt32, "INT32", 4},        {RtdeType::kDouble, "DOUBLE", 8},
    {RtdeType::kVector3d, "VECTOR3D", 24}, {RtdeType::kVector6d, "VECTOR6D", 48},
    {RtdeType::kVector6Int32, "VECTOR6INT32", 24}, {RtdeType::kVector6Uint32, "VECTOR6UINT32", 24},
};

const TypeInfo& Info(RtdeType t) {
  for (const TypeInfo& i : kTypes)
    if (i.type == t) return i;
  return kTypes[0];
}

}  // namespace

const char* RtdePackageTypeName(RtdePackageType type) {
  switch (type) {
    case RtdePackageType::kRequestProtocolVersion: return "REQUEST_PROTOCOL_VERSION";
    case RtdePackageType::kGetUrControlVersion: return "GET_URCONTROL_VERSION";
    case RtdePackageType::kTextMessage: return "TEXT_MESSAGE";
    case RtdePackageType::kDataPackage: return "DATA_PACKAGE";
    case RtdePackageType::kSetupOutputs: return "CONTROL_PACKAGE_SETUP_OUTPUTS";
    case RtdePackageType::kSetupInputs: return "CONTROL_PACKAGE_SETUP_INPUTS";
    case RtdePackageType::kStart: return "CONTROL_PACKAGE_START";
    case RtdePackageType::kPause: return "CONTROL_PACKAGE_PAUSE";
  }
  return "UNKNOWN";
}

bool IsRtdePackageType(std::uint8_t b) {
  switch (b) {
    case 'V': case 'v': case 'M': case 'U': case 'O': case 'I': case 'S': case 'P': return true;
    default: return false;
  }
}

const char* RtdeTypeName(RtdeType type) { return Info(type).name; }

std::optional<RtdeType> RtdeTypeFromName(std::string_view name) {
  for (const TypeInfo& i : kTypes)
    if (name == i.name) return i.type;
  return std::nullopt;
}

std::size_t RtdeTypeSize(RtdeType type) { return Info(type).size; }

RtdeType TypeOf(const RtdeValue& v) {
  static constexpr RtdeType kByIndex[] = {RtdeType::kBool,     RtdeType::kUint8,        RtdeType::kUint32,
                                          RtdeType::kUint64,   RtdeType::kInt32,        RtdeType::kDouble,
                                          RtdeType::kVector3d, RtdeType::kVector6d,     RtdeType::kVector6Int32,
                                          RtdeType::kVector6Uint32};
  return kByIndex[v.index()];
}

std::vector<std::uint8_t> EncodePackage(RtdePackageType type, const std::vector<std::uint8_t>& payload) {
  const std::size_t size = payload.size() + 3;
  if (size > 0xFFFF) throw std::invalid_argument("RTDE package of " + std::to_string(size) + " bytes exceeds 65535");
  std::vector<std::uint8_t> out;
  out.reserve(size);
  out.push_back(static_cast<std::uint8_t>(size >> 8));
  out.push_back(static_cast<std::uint8_t>(size & 0xFF));
  out.push_back(static_cast<std::uint8_t>(type));
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

void RtdeDecoder::Feed(const std::uint8_t* data, std::size_t size) { buffer_.insert(buffer_.end(), data, data + size); }

std::optional<RtdePackage> RtdeDecoder::Next() {
  if (buffer_.size() < 3) return std::nullopt;
  const std::size_t size = (std::size_t{buffer_[0]} << 8) | buffer_[1];
  if (size < 3)
    throw RtdeProtocolError("malformed RTDE package: size field " + std::to_string(size) + " is under the 3-byte header");
  if (!IsRtdePackageType(buffer_[2]))
    throw RtdeProtocolError("malformed RTDE package: unknown package type " + std::to_string(buffer_[2]));
  if (buffer_.size() < size) return std::nullopt;
  RtdePackage p;
  p.type = static_cast<RtdePackageType>(buffer_[2]);
  p.payload.assign(buffer_.begin() + 3, buffer_.begin() + static_cast<std::ptrdiff_t>(size));
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(size));
  return p;
}

void PayloadWriter::U16(std::uint16_t v) {
  U8(static_cast<std::uint8_t>(v >> 8));
  U8(static_cast<std::uint8_t>(v));
}
void PayloadWriter::U32(std::uint32_t v) {
  U16(static_cast<std::uint16_t>(v >> 16));
  U16(static_cast<std::uint16_t>(v));
}
void PayloadWriter::U64(std::uint64_t v) {
  U32(static_cast<std::uint32_t>(v >> 32));
  U32(static_cast<std::uint32_t>(v));
}
void PayloadWriter::F64(double v) { U64(std::bit_cast<std::uint64_t>(v)); }

void PayloadWriter::Value(const RtdeValue& value) {
  std::visit(
      [this](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) U8(v ? 1 : 0);
        else if constexpr (std::is_same_v<T, std::uint8_t>) U8(v);
        else if constexpr (std::is_same_v<T, std::uint32_t>) U32(v);
        else if constexpr (std::is_same_v<T, std::uint64_t>) U64(v);
        else if constexpr (std::is_same_v<T, std::int32_t>) U32(static_cast<std::uint32_t>(v));
        else if constexpr (std::is_same_v<T, double>) F64(v);
        else if constexpr (std::is_same_v<T, std::array<double, 3>> || std::is_same_v<T, std::array<double, 6>>) {
          for (double d : v) F64(d);
        } else if constexpr (std::is_same_v<T, std::array<std::int32_t, 6>>) {
          for (std::int32_t d : v) U32(static_cast<std::uint32_t>(d));
        } else {
          for (std::uint32_t d : v) U32(d);
        }
      },
      value);
}

void PayloadReader::Need(std::size_t n) const {
  if (p_.size() - at_ < n)
    throw RtdeProtocolError(std::string("malformed RTDE ") + what_ + ": payload of " + std::to_string(p_.size()) +
                            " bytes ends early");
}
std::uint8_t PayloadReader::U8() {
  Need(1);
  return p_[at_++];
}
std::uint16_t PayloadReader::U16() {
  const std::uint16_t hi = U8();
  return static_cast<std::uint16_t>((hi << 8) | U8());
}
std::uint32_t PayloadReader::U32() {
  const std::uint32_t hi = U16();
  return (hi << 16) | U16();
}
std::uint64_t PayloadReader::U64() {
  const std::uint64_t hi = U32();
  return (hi << 32) | U32();
}
double PayloadReader::F64() { return std::bit_cast<double>(U64()); }
std::string PayloadReader::String(std::size_t n) {
  Need(n);
  std::string s(p_.begin() + static_cast<std::ptrdiff_t>(at_), p_.begin() + static_cast<std::ptrdiff_t>(at_ + n));
  at_ += n;
  return s;
}
std::string PayloadReader::Rest() { return String(remaining()); }

RtdeValue PayloadReader::Value(RtdeType type) {
  switch (type) {
    case RtdeType::kBool: return U8() != 0;
    case RtdeType::kUint8: return U8();
    case RtdeType::kUint32: return U32();
    case RtdeType::kUint64: return U64();
    case RtdeType::kInt32: return static_cast<std::int32_t>(U32());
    case RtdeType::kDouble: return F64();
    case RtdeType::kVector3d: {
      std::array<double, 3> a;
      for (double& d : a) d = F64();
      return a;
    }
    case RtdeType::kVector6d: {
      std::array<double, 6> a;
      for (double& d : a) d = F64();
      return a;
    }
    case RtdeType::kVector6Int32: {
      std::array<std::int32_t, 6> a;
      for (std::int32_t& d : a) d = static_cast<std::int32_t>(U32());
      return a;
    }
    case RtdeType::kVector6Uint32: {
      std::array<std::uint32_t, 6> a;
      for (std::uint32_t& d : a) d = U32();
      return a;
    }
  }
  throw RtdeProtocolError("unknown RTDE type");
}

std::vector<std::uint8_t> EncodeTextMessage(const RtdeTextMessage& m) {
  if (m.message.size() > 255 || m.source.size() > 255)
    throw std::invalid_argument("RTDE text message or source longer than 255 bytes");
  PayloadWriter w;
  w.U8(static_cast<std::uint8_t>(m.message.size()));
  w.Raw(m.message);
  w.U8(static_cast<std::uint8_t>(m.source.size()));
  w.Raw(m.source);
  w.U8(static_cast<std::uint8_t>(m.level));
  return w.bytes();
}

RtdeTextMessage DecodeTextMessage(const std::vector<std::uint8_t>& payload) {
  PayloadReader r(payload, "text message");
  RtdeTextMessage m;
  m.message = r.String(r.U8());
  m.source = r.String(r.U8());
  const std::uint8_t level = r.U8();
  m.level = level <= 3 ? static_cast<RtdeMessageLevel>(level) : RtdeMessageLevel::kInfo;
  return m;
}

std::vector<std::string> SplitNames(std::string_view s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t comma = s.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? s.size() : comma;
    out.emplace_back(s.substr(start, end - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (out.size() == 1 && out[0].empty()) out.clear();
  return out;
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) s += ',';
    s += names[i];
  }
  return s;
}

std::vector<std::uint8_t> EncodeDataPayload(std::uint8_t recipe_id, const std::vector<RtdeType>& types,
                                            const std::vector<RtdeValue>& values) {
  if (types.size() != values.size())
    throw std::invalid_argument("RTDE data: " + std::to_string(values.size()) + " values for a recipe of " +
                                std::to_string(types.size()));
  PayloadWriter w;
  w.U8(recipe_id);
  for (std::size_t i = 0; i < types.size(); ++i) {
    if (TypeOf(values[i]) != types[i])
      throw std::invalid_argument(std::string("RTDE data: value ") + std::to_string(i) + " is " +
                                  RtdeTypeName(TypeOf(values[i])) + ", the recipe wants " + RtdeTypeName(types[i]));
    w.Value(values[i]);
  }
  return w.bytes();
}

std::vector<RtdeValue> DecodeDataPayload(const std::vector<std::uint8_t>& payload, const std::vector<RtdeType>& types,
                                         std::uint8_t* recipe_id) {
  std::size_t expected = 1;
  for (RtdeType t : types) expected += RtdeTypeSize(t);
  if (payload.size() != expected)
    throw RtdeProtocolError("malformed RTDE data package: " + std::to_string(payload.size()) +
                            " payload bytes, the recipe needs " + std::to_string(expected));
  PayloadReader r(payload, "data package");
  const std::uint8_t id = r.U8();
  if (recipe_id != nullptr) *recipe_id = id;
  std::vector<RtdeValue> values;
  values.reserve(types.size());
  for (RtdeType t : types) values.push_back(r.Value(t));
  return values;
}

}  // namespace packbot::robot::ur
