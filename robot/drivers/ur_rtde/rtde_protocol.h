#pragma once
// The wire format of Universal Robots' Real-Time Data Exchange (RTDE, TCP port 30004),
// protocol version 2: every package is a big-endian uint16 size (header included), a uint8
// type, then the payload. Value types by their RTDE names (BOOL, UINT8, UINT32, UINT64,
// INT32, DOUBLE, VECTOR3D, VECTOR6D, VECTOR6INT32, VECTOR6UINT32); the names are used only
// at the wire, inside the code they are RtdeType.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace packbot::robot::ur {

enum class RtdePackageType : std::uint8_t {
  kRequestProtocolVersion = 'V',
  kGetUrControlVersion = 'v',
  kTextMessage = 'M',
  kDataPackage = 'U',
  kSetupOutputs = 'O',
  kSetupInputs = 'I',
  kStart = 'S',
  kPause = 'P',
};

/// "REQUEST_PROTOCOL_VERSION", ... (for messages).
const char* RtdePackageTypeName(RtdePackageType type);
bool IsRtdePackageType(std::uint8_t byte);

enum class RtdeType {
  kBool,
  kUint8,
  kUint32,
  kUint64,
  kInt32,
  kDouble,
  kVector3d,
  kVector6d,
  kVector6Int32,
  kVector6Uint32
};

/// The RTDE name ("VECTOR6D").
const char* RtdeTypeName(RtdeType type);
/// The type of an RTDE name; nullopt for anything else (including NOT_FOUND and IN_USE).
std::optional<RtdeType> RtdeTypeFromName(std::string_view name);
/// Bytes on the wire.
std::size_t RtdeTypeSize(RtdeType type);

using RtdeValue = std::variant<bool, std::uint8_t, std::uint32_t, std::uint64_t, std::int32_t,
                               double, std::array<double, 3>, std::array<double, 6>,
                               std::array<std::int32_t, 6>, std::array<std::uint32_t, 6>>;

/// The RtdeType a value holds.
RtdeType TypeOf(const RtdeValue& value);

/// A package that does not follow the protocol (short, unknown type, wrong payload size).
class RtdeProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RtdePackage {
  RtdePackageType type = RtdePackageType::kTextMessage;
  std::vector<std::uint8_t> payload;
};

/// Header + payload. Throws std::invalid_argument when it exceeds 65535 bytes.
std::vector<std::uint8_t> EncodePackage(RtdePackageType type,
                                        const std::vector<std::uint8_t>& payload);

/// Splits a byte stream into packages. A size under 3 or an unknown type cannot be
/// resynchronised (RTDE has no start marker): Next() throws RtdeProtocolError and the
/// decoder stays broken until Reset().
class RtdeDecoder {
 public:
  void Feed(const std::uint8_t* data, std::size_t size);
  /// The next complete package, if one has arrived.
  std::optional<RtdePackage> Next();
  void Reset() { buffer_.clear(); }
  std::size_t buffered() const { return buffer_.size(); }

 private:
  std::vector<std::uint8_t> buffer_;
};

/// Big-endian fields into a payload.
class PayloadWriter {
 public:
  void U8(std::uint8_t v) { bytes_.push_back(v); }
  void U16(std::uint16_t v);
  void U32(std::uint32_t v);
  void U64(std::uint64_t v);
  void F64(double v);
  void Raw(std::string_view s) { bytes_.insert(bytes_.end(), s.begin(), s.end()); }
  void Value(const RtdeValue& v);
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

/// Big-endian fields out of a payload; reading past its end throws RtdeProtocolError
/// naming `what`.
class PayloadReader {
 public:
  PayloadReader(const std::vector<std::uint8_t>& payload, const char* what)
      : p_(payload), what_(what) {}
  /// It keeps a reference: a temporary payload would dangle.
  PayloadReader(std::vector<std::uint8_t>&&, const char*) = delete;
  std::uint8_t U8();
  std::uint16_t U16();
  std::uint32_t U32();
  std::uint64_t U64();
  double F64();
  std::string String(std::size_t n);
  std::string Rest();
  RtdeValue Value(RtdeType type);
  std::size_t remaining() const { return p_.size() - at_; }

 private:
  void Need(std::size_t n) const;
  const std::vector<std::uint8_t>& p_;
  const char* what_;
  std::size_t at_ = 0;
};

/// A text message (protocol v2 layout both ways: uint8 length + message, uint8 length +
/// source, uint8 warning level).
enum class RtdeMessageLevel : std::uint8_t { kException = 0, kError = 1, kWarning = 2, kInfo = 3 };
struct RtdeTextMessage {
  std::string message;
  std::string source;
  RtdeMessageLevel level = RtdeMessageLevel::kInfo;
};
std::vector<std::uint8_t> EncodeTextMessage(const RtdeTextMessage& m);
RtdeTextMessage DecodeTextMessage(const std::vector<std::uint8_t>& payload);

/// "a,b,c" <-> {"a", "b", "c"}.
std::vector<std::string> SplitNames(std::string_view comma_separated);
std::string JoinNames(const std::vector<std::string>& names);

/// A recipe's values in order, after the recipe id.
std::vector<std::uint8_t> EncodeDataPayload(std::uint8_t recipe_id,
                                            const std::vector<RtdeType>& types,
                                            const std::vector<RtdeValue>& values);
/// Throws RtdeProtocolError when the payload is not exactly the recipe's size.
std::vector<RtdeValue> DecodeDataPayload(const std::vector<std::uint8_t>& payload,
                                         const std::vector<RtdeType>& types,
                                         std::uint8_t* recipe_id);

}  // namespace packbot::robot::ur
