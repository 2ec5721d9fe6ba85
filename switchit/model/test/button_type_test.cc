#include "switchit/model/button_type.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace packbot::switchit {
namespace {

TEST(ButtonType, NamesRoundTrip) {
  EXPECT_EQ(AllButtonTypes().size(), 6u);
  for (ButtonType t : AllButtonTypes()) EXPECT_EQ(ButtonTypeByName(ButtonTypeName(t)), t);
  for (Operation o : {Operation::kMomentary, Operation::kAlternating, Operation::kLatching}) {
    EXPECT_EQ(OperationByName(OperationName(o)), o);
  }
}

TEST(ButtonType, UnknownNamesSayWhatIsAllowed) {
  try {
    ButtonTypeByName("lever");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("toggle"), std::string::npos);
  }
  EXPECT_THROW(OperationByName("sticky"), std::invalid_argument);
}

TEST(ButtonType, OperationsFollowTheTaxonomy) {
  EXPECT_EQ(OperationsOf(ButtonType::kPush),
            (std::vector<Operation>{Operation::kMomentary, Operation::kLatching}));
  for (ButtonType t : {ButtonType::kToggle, ButtonType::kRocker, ButtonType::kPull}) {
    EXPECT_EQ(OperationsOf(t), std::vector<Operation>{Operation::kAlternating});
  }
}

}  // namespace
}  // namespace packbot::switchit
