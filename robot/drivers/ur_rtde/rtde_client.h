#pragma once
// An RTDE client (protocol version 2; recipes and data need it) over a byte stream: version
// negotiation, the controller's version, output and input recipes, start / pause, data packages
// both ways and the controller's text messages. Every failure is an RtdeError whose kind says what
// to do: a refused version or recipe (fix the request), a variable the controller does not know or
// another client holds (NOT_FOUND / IN_USE, named), no reply in time, a malformed package or
// a closed link (reconnect).
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "robot/drivers/serial/byte_stream.h"
#include "robot/drivers/ur_rtde/rtde_protocol.h"

namespace packbot::robot::ur {

enum class RtdeErrorKind { kRefused, kNotFound, kInUse, kTimeout, kMalformed, kLinkDown };
const char* RtdeErrorKindName(RtdeErrorKind kind);

class RtdeError : public std::runtime_error {
 public:
  RtdeError(RtdeErrorKind kind, const std::string& message)
      : std::runtime_error(message), kind_(kind) {}
  RtdeErrorKind kind() const { return kind_; }

 private:
  RtdeErrorKind kind_;
};

/// A recipe the controller accepted: its id and the variables' names and types in order.
struct RtdeRecipe {
  std::uint8_t id = 0;
  std::vector<std::string> names;
  std::vector<RtdeType> types;
  /// Position of `name`; throws std::out_of_range naming it.
  std::size_t IndexOf(const std::string& name) const;
};

struct UrControlVersion {
  std::uint32_t major = 0, minor = 0, bugfix = 0, build = 0;
};

struct RtdeClientOptions {
  /// How long a request waits for its reply (s, > 0).
  double reply_timeout_s = 1.0;
  /// Text messages kept (the oldest are dropped).
  std::size_t max_text_messages = 100;
};

class RtdeClient {
 public:
  /// Takes the stream (TcpStream::Connect(host, 30004, ...) on a robot). Throws
  /// std::invalid_argument for bad options.
  explicit RtdeClient(std::unique_ptr<drivers::ByteStream> stream,
                      const RtdeClientOptions& options = {});

  /// Asks for `version`; kRefused if the controller does not speak it.
  void NegotiateProtocolVersion(std::uint16_t version = 2);
  UrControlVersion GetControllerVersion();
  /// Outputs streamed at `frequency_hz` once started. kNotFound names the variables the
  /// controller does not know; kRefused if it rejects the recipe otherwise.
  RtdeRecipe SetupOutputs(const std::vector<std::string>& names, double frequency_hz);
  /// Inputs this client will write. kInUse names variables another client already writes.
  RtdeRecipe SetupInputs(const std::vector<std::string>& names);
  void Start();
  void Pause();

  /// The next data package of the output recipe, or nullopt when none arrives within
  /// `timeout_s`. Text messages that arrive on the way are kept (text_messages()).
  std::optional<std::vector<RtdeValue>> ReceiveOutputs(double timeout_s);
  /// The newest output package already received (older ones dropped), waiting at most
  /// `timeout_s` for one if none is buffered.
  std::optional<std::vector<RtdeValue>> ReceiveLatestOutputs(double timeout_s);
  /// Values in the order of `recipe` (one SetupInputs returned).
  void SendInputs(const RtdeRecipe& recipe, const std::vector<RtdeValue>& values);
  /// A message for the controller's log.
  void SendTextMessage(const RtdeTextMessage& message);

  const std::vector<RtdeTextMessage>& text_messages() const { return text_messages_; }
  const std::optional<RtdeRecipe>& output_recipe() const { return output_recipe_; }
  /// Data packages that arrived while a request waited for its reply (skipped).
  long skipped_data_packages() const { return skipped_data_; }

 private:
  std::optional<RtdePackage> NextPackage(double timeout_s);
  RtdePackage AwaitReply(RtdePackageType type);
  void Send(RtdePackageType type, const std::vector<std::uint8_t>& payload);
  void Keep(const RtdePackage& text);
  void RequireVersion2(const char* what);
  RtdeRecipe ReadRecipeReply(RtdePackageType type, const std::vector<std::string>& names,
                             const char* what);
  [[noreturn]] void Fail(RtdeErrorKind kind, const std::string& message);

  std::unique_ptr<drivers::ByteStream> stream_;
  RtdeClientOptions options_;
  RtdeDecoder decoder_;
  bool broken_ = false;
  std::uint16_t protocol_version_ = 1;
  std::optional<RtdeRecipe> output_recipe_;
  std::vector<RtdeTextMessage> text_messages_;
  long skipped_data_ = 0;
};

}  // namespace packbot::robot::ur
