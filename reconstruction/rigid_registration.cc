#include "reconstruction/rigid_registration.h"

namespace packbot::reconstruction {

const char* RegistrationMethodName(RegistrationMethod method) {
  switch (method) {
    case RegistrationMethod::kNone:
      return "none";
    case RegistrationMethod::kFeatures:
      return "features";
    case RegistrationMethod::kIcp:
      return "icp";
  }
  return "none";
}

}  // namespace packbot::reconstruction
