#include "switchit/model/button_type.h"

#include <stdexcept>

namespace packbot::switchit {

const std::vector<ButtonType>& AllButtonTypes() {
  static const std::vector<ButtonType> all = {ButtonType::kPush,   ButtonType::kToggle,   ButtonType::kSlider,
                                              ButtonType::kRocker, ButtonType::kTurnKnob, ButtonType::kPull};
  return all;
}

const char* ButtonTypeName(ButtonType type) {
  switch (type) {
    case ButtonType::kPush: return "push";
    case ButtonType::kToggle: return "toggle";
    case ButtonType::kSlider: return "slider";
    case ButtonType::kRocker: return "rocker";
    case ButtonType::kTurnKnob: return "turn";
    case ButtonType::kPull: return "pull";
  }
  return "?";
}

ButtonType ButtonTypeByName(const std::string& name) {
  for (ButtonType t : AllButtonTypes()) {
    if (name == ButtonTypeName(t)) return t;
  }
  throw std::invalid_argument("unknown button type '" + name +
                              "' (use push, toggle, slider, rocker, turn or pull)");
}

const char* OperationName(Operation operation) {
  switch (operation) {
    case Operation::kMomentary: return "momentary";
    case Operation::kAlternating: return "alternating";
    case Operation::kLatching: return "latching";
  }
  return "?";
}

Operation OperationByName(const std::string& name) {
  for (Operation o : {Operation::kMomentary, Operation::kAlternating, Operation::kLatching}) {
    if (name == OperationName(o)) return o;
  }
  throw std::invalid_argument("unknown operation '" + name + "' (use momentary, alternating or latching)");
}

const std::vector<Operation>& OperationsOf(ButtonType type) {
  static const std::vector<Operation> push = {Operation::kMomentary, Operation::kLatching};
  static const std::vector<Operation> alternating = {Operation::kAlternating};
  return type == ButtonType::kPush ? push : alternating;
}

}  // namespace packbot::switchit
