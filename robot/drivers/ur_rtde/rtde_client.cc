#include "robot/drivers/ur_rtde/rtde_client.h"

#include <chrono>

namespace packbot::robot::ur {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsUntil(Clock::time_point t) {
  return std::chrono::duration<double>(t - Clock::now()).count();
}

Clock::time_point After(double s) {
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

}  // namespace

const char* RtdeErrorKindName(RtdeErrorKind kind) {
  switch (kind) {
    case RtdeErrorKind::kRefused:
      return "refused";
    case RtdeErrorKind::kNotFound:
      return "not found";
    case RtdeErrorKind::kInUse:
      return "in use";
    case RtdeErrorKind::kTimeout:
      return "timeout";
    case RtdeErrorKind::kMalformed:
      return "malformed";
    case RtdeErrorKind::kLinkDown:
      return "link down";
  }
  return "unknown";
}

std::size_t RtdeRecipe::IndexOf(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i;
  throw std::out_of_range("RTDE recipe " + std::to_string(id) + " has no variable '" + name + "'");
}

RtdeClient::RtdeClient(std::unique_ptr<drivers::ByteStream> stream,
                       const RtdeClientOptions& options)
    : stream_(std::move(stream)), options_(options) {
  if (stream_ == nullptr) throw std::invalid_argument("RtdeClient: no stream");
  if (!(options_.reply_timeout_s > 0.0))
    throw std::invalid_argument("RtdeClient: reply_timeout_s must be > 0");
}

void RtdeClient::Fail(RtdeErrorKind kind, const std::string& message) {
  if (kind == RtdeErrorKind::kMalformed || kind == RtdeErrorKind::kLinkDown) broken_ = true;
  std::string m = "RTDE: " + message;
  if (!text_messages_.empty() &&
      (kind == RtdeErrorKind::kTimeout || kind == RtdeErrorKind::kRefused))
    m += " (the controller's last message: \"" + text_messages_.back().message + "\")";
  throw RtdeError(kind, m);
}

void RtdeClient::RequireVersion2(const char* what) {
  if (protocol_version_ < 2)
    Fail(RtdeErrorKind::kRefused,
         std::string("this client sets up ") + what +
             " recipes in protocol version 2 only: call NegotiateProtocolVersion(2) first");
}

void RtdeClient::Send(RtdePackageType type, const std::vector<std::uint8_t>& payload) {
  if (broken_) Fail(RtdeErrorKind::kLinkDown, "the connection failed earlier; reconnect");
  const std::vector<std::uint8_t> bytes = EncodePackage(type, payload);
  try {
    stream_->Write(bytes.data(), bytes.size());
  } catch (const std::runtime_error& e) {
    Fail(RtdeErrorKind::kLinkDown,
         std::string("sending ") + RtdePackageTypeName(type) + ": " + e.what());
  }
}

std::optional<RtdePackage> RtdeClient::NextPackage(double timeout_s) {
  if (broken_) Fail(RtdeErrorKind::kLinkDown, "the connection failed earlier; reconnect");
  const Clock::time_point deadline = After(timeout_s);
  std::uint8_t buf[4096];
  for (;;) {
    try {
      if (std::optional<RtdePackage> p = decoder_.Next()) return p;
    } catch (const RtdeProtocolError& e) {
      Fail(RtdeErrorKind::kMalformed, e.what());
    }
    std::size_t n = 0;
    try {
      n = stream_->Read(buf, sizeof(buf), std::max(0.0, SecondsUntil(deadline)));
    } catch (const std::runtime_error& e) {
      Fail(RtdeErrorKind::kLinkDown, e.what());
    }
    if (n == 0) {
      if (SecondsUntil(deadline) <= 0.0) return std::nullopt;
      continue;
    }
    decoder_.Feed(buf, n);
  }
}

void RtdeClient::Keep(const RtdePackage& p) {
  try {
    text_messages_.push_back(DecodeTextMessage(p.payload));
  } catch (const RtdeProtocolError& e) {
    Fail(RtdeErrorKind::kMalformed, e.what());
  }
  if (text_messages_.size() > options_.max_text_messages)
    text_messages_.erase(text_messages_.begin());
}

RtdePackage RtdeClient::AwaitReply(RtdePackageType type) {
  const Clock::time_point deadline = After(options_.reply_timeout_s);
  for (;;) {
    std::optional<RtdePackage> p = NextPackage(std::max(0.0, SecondsUntil(deadline)));
    if (!p)
      Fail(RtdeErrorKind::kTimeout, std::string("no reply to ") + RtdePackageTypeName(type) +
                                        " within " + std::to_string(options_.reply_timeout_s) +
                                        " s");
    if (p->type == type) return *p;
    if (p->type == RtdePackageType::kTextMessage)
      Keep(*p);
    else if (p->type == RtdePackageType::kDataPackage)
      ++skipped_data_;
    else
      Fail(RtdeErrorKind::kMalformed, std::string("expected a reply to ") +
                                          RtdePackageTypeName(type) + ", got " +
                                          RtdePackageTypeName(p->type));
  }
}

void RtdeClient::NegotiateProtocolVersion(std::uint16_t version) {
  PayloadWriter w;
  w.U16(version);
  Send(RtdePackageType::kRequestProtocolVersion, w.bytes());
  const RtdePackage reply = AwaitReply(RtdePackageType::kRequestProtocolVersion);
  PayloadReader r(reply.payload, "protocol version reply");
  std::uint8_t accepted = 0;
  try {
    accepted = r.U8();
  } catch (const RtdeProtocolError& e) {
    Fail(RtdeErrorKind::kMalformed, e.what());
  }
  if (accepted == 0)
    Fail(RtdeErrorKind::kRefused,
         "the controller does not speak protocol version " + std::to_string(version) +
             " (a CB3 before 3.5 or an e-Series before 5.0 speaks only version 1)");
  protocol_version_ = version;
}

UrControlVersion RtdeClient::GetControllerVersion() {
  Send(RtdePackageType::kGetUrControlVersion, {});
  const RtdePackage reply = AwaitReply(RtdePackageType::kGetUrControlVersion);
  PayloadReader r(reply.payload, "controller version reply");
  UrControlVersion v;
  try {
    v.major = r.U32();
    v.minor = r.U32();
    v.bugfix = r.U32();
    v.build = r.U32();
  } catch (const RtdeProtocolError& e) {
    Fail(RtdeErrorKind::kMalformed, e.what());
  }
  return v;
}

namespace {

// The reply to a recipe setup: its id and the types, or the names the controller marked.
struct RecipeReply {
  std::uint8_t id = 0;
  std::vector<std::string> type_names;
};

std::string Marked(const std::vector<std::string>& names, const std::vector<std::string>& types,
                   const char* mark) {
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < types.size(); ++i)
    if (types[i] == mark) out += (out.empty() ? "" : ", ") + names[i];
  return out;
}

}  // namespace

RtdeRecipe RtdeClient::ReadRecipeReply(RtdePackageType type, const std::vector<std::string>& names,
                                       const char* what) {
  const RtdePackage reply = AwaitReply(type);
  PayloadReader r(reply.payload, what);
  RtdeRecipe recipe;
  std::vector<std::string> types;
  try {
    recipe.id = r.U8();
    types = SplitNames(r.Rest());
  } catch (const RtdeProtocolError& e) {
    Fail(RtdeErrorKind::kMalformed, e.what());
  }
  const std::string kind = type == RtdePackageType::kSetupOutputs ? "output" : "input";
  if (types.size() != names.size())
    Fail(RtdeErrorKind::kMalformed, kind + " setup reply has " + std::to_string(types.size()) +
                                        " types for " + std::to_string(names.size()) +
                                        " variables");
  if (const std::string nf = Marked(names, types, "NOT_FOUND"); !nf.empty())
    Fail(RtdeErrorKind::kNotFound,
         "the controller has no " + kind + " variable(s): " + nf +
             " (check the spelling against the RTDE guide for this controller version)");
  if (const std::string used = Marked(names, types, "IN_USE"); !used.empty())
    Fail(RtdeErrorKind::kInUse,
         "another RTDE client already writes: " + used + " (stop it, or use other registers)");
  for (std::size_t i = 0; i < types.size(); ++i) {
    const std::optional<RtdeType> t = RtdeTypeFromName(types[i]);
    if (!t)
      Fail(RtdeErrorKind::kMalformed,
           kind + " '" + names[i] + "' has unknown type '" + types[i] + "'");
    recipe.types.push_back(*t);
  }
  if (recipe.id == 0)
    Fail(RtdeErrorKind::kRefused, "the controller refused the " + kind + " recipe");
  recipe.names = names;
  return recipe;
}

RtdeRecipe RtdeClient::SetupOutputs(const std::vector<std::string>& names, double frequency_hz) {
  if (names.empty()) throw std::invalid_argument("RTDE output recipe: no variables");
  if (!(frequency_hz > 0.0) || frequency_hz > 500.0)
    throw std::invalid_argument("RTDE output frequency must be in (0, 500] Hz, got " +
                                std::to_string(frequency_hz));
  RequireVersion2("output");
  PayloadWriter w;
  w.F64(frequency_hz);
  w.Raw(JoinNames(names));
  Send(RtdePackageType::kSetupOutputs, w.bytes());
  output_recipe_ = ReadRecipeReply(RtdePackageType::kSetupOutputs, names, "output setup reply");
  return *output_recipe_;
}

RtdeRecipe RtdeClient::SetupInputs(const std::vector<std::string>& names) {
  if (names.empty()) throw std::invalid_argument("RTDE input recipe: no variables");
  RequireVersion2("input");
  PayloadWriter w;
  w.Raw(JoinNames(names));
  Send(RtdePackageType::kSetupInputs, w.bytes());
  return ReadRecipeReply(RtdePackageType::kSetupInputs, names, "input setup reply");
}

void RtdeClient::Start() {
  if (!output_recipe_) throw std::logic_error("RTDE: set up the outputs before Start()");
  Send(RtdePackageType::kStart, {});
  const RtdePackage reply = AwaitReply(RtdePackageType::kStart);
  if (reply.payload.size() != 1)
    Fail(RtdeErrorKind::kMalformed,
         "start reply of " + std::to_string(reply.payload.size()) + " bytes");
  if (reply.payload[0] == 0)
    Fail(RtdeErrorKind::kRefused, "the controller refused to start the data stream");
}

void RtdeClient::Pause() {
  Send(RtdePackageType::kPause, {});
  const RtdePackage reply = AwaitReply(RtdePackageType::kPause);
  if (reply.payload.size() != 1)
    Fail(RtdeErrorKind::kMalformed,
         "pause reply of " + std::to_string(reply.payload.size()) + " bytes");
  if (reply.payload[0] == 0)
    Fail(RtdeErrorKind::kRefused, "the controller refused to pause the data stream");
}

std::optional<std::vector<RtdeValue>> RtdeClient::ReceiveOutputs(double timeout_s) {
  if (!output_recipe_) throw std::logic_error("RTDE: set up the outputs before receiving them");
  const Clock::time_point deadline = After(timeout_s);
  for (;;) {
    std::optional<RtdePackage> p = NextPackage(std::max(0.0, SecondsUntil(deadline)));
    if (!p) return std::nullopt;
    if (p->type == RtdePackageType::kTextMessage) {
      Keep(*p);
      continue;
    }
    if (p->type != RtdePackageType::kDataPackage)
      Fail(RtdeErrorKind::kMalformed,
           std::string("unexpected ") + RtdePackageTypeName(p->type) + " in the data stream");
    std::uint8_t id = 0;
    std::vector<RtdeValue> values;
    try {
      values = DecodeDataPayload(p->payload, output_recipe_->types, &id);
    } catch (const RtdeProtocolError& e) {
      Fail(RtdeErrorKind::kMalformed, e.what());
    }
    if (id != output_recipe_->id)
      Fail(RtdeErrorKind::kMalformed, "data package of recipe " + std::to_string(id) +
                                          ", expected " + std::to_string(output_recipe_->id));
    return values;
  }
}

std::optional<std::vector<RtdeValue>> RtdeClient::ReceiveLatestOutputs(double timeout_s) {
  std::optional<std::vector<RtdeValue>> latest = ReceiveOutputs(timeout_s);
  if (!latest) return latest;
  while (std::optional<std::vector<RtdeValue>> next = ReceiveOutputs(0.0)) latest = std::move(next);
  return latest;
}

void RtdeClient::SendInputs(const RtdeRecipe& recipe, const std::vector<RtdeValue>& values) {
  Send(RtdePackageType::kDataPackage, EncodeDataPayload(recipe.id, recipe.types, values));
}

void RtdeClient::SendTextMessage(const RtdeTextMessage& message) {
  Send(RtdePackageType::kTextMessage, EncodeTextMessage(message));
}

}  // namespace packbot::robot::ur
