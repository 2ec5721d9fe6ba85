#pragma once
// The button taxonomy of the dissertation's Ch. 6 (Sec. 6.3.1-6.3.2, Fig. 6.2): six types of
// switches made for people and the three ways they operate.
#include <string>
#include <vector>

namespace packbot::switchit {

enum class ButtonType { kPush, kToggle, kSlider, kRocker, kTurnKnob, kPull };

/// Momentary: active only while pressed, a spring returns it. Alternating: the state holds
/// after release and another force changes it back (toggles, rockers, pull buttons).
/// Latching: a second press in the same place and direction releases it (some push buttons).
enum class Operation { kMomentary, kAlternating, kLatching };

/// Every type, in the order of Table 6.1 (push, toggle, slider, rocker, turn, pull).
const std::vector<ButtonType>& AllButtonTypes();

/// Names used at the I/O boundary: "push", "toggle", "slider", "rocker", "turn", "pull".
const char* ButtonTypeName(ButtonType type);
/// Throws std::invalid_argument listing the names for an unknown one.
ButtonType ButtonTypeByName(const std::string& name);

/// "momentary", "alternating", "latching".
const char* OperationName(Operation operation);
/// Throws std::invalid_argument listing the names for an unknown one.
Operation OperationByName(const std::string& name);

/// The operations a type can have: push buttons are momentary or latching; toggles,
/// rockers and pull buttons alternate; sliders and turn knobs hold any position
/// (alternating, with a continuum of states).
const std::vector<Operation>& OperationsOf(ButtonType type);

}  // namespace packbot::switchit
