// Who drives: owner changes counted from the publication handles of accepted commands, and a
// warning when several matched writers share the top ownership strength (once per such set).
#include "services/sip_bridge/command_ownership.h"

#include <gtest/gtest.h>

namespace pmesh::sip_bridge {
namespace {

TEST(CommandOwnership, TheFirstOwnerIsNotAChange) {
  CommandOwnership o;
  EXPECT_TRUE(o.on_command(7));
  EXPECT_FALSE(o.on_command(7));
  EXPECT_EQ(o.owner_changes(), 0u);
  EXPECT_EQ(o.owner(), 7u);
}

TEST(CommandOwnership, TakingOverAndHandingBackAreTwoChanges) {
  CommandOwnership o;
  o.on_command(1);               // the controller
  EXPECT_TRUE(o.on_command(2));  // an operator takes over
  EXPECT_FALSE(o.on_command(2));
  EXPECT_TRUE(o.on_command(1));  // and hands back
  EXPECT_EQ(o.owner_changes(), 2u);
}

TEST(CommandOwnership, TwoWritersAtTheTopStrengthAreWarnedAboutOnce) {
  CommandOwnership o;
  EXPECT_FALSE(o.on_writers({{1, "aa", 100}, {2, "bb", 50}}));
  const auto warning = o.on_writers({{1, "aa", 100}, {2, "bb", 50}, {3, "cc", 100}});
  ASSERT_TRUE(warning);
  EXPECT_NE(warning->find("2 WheelCommand writers share the top ownership strength 100"),
            std::string::npos)
      << *warning;
  EXPECT_NE(warning->find("writer aa (strength 100)"), std::string::npos) << *warning;
  EXPECT_NE(warning->find("writer cc (strength 100)"), std::string::npos) << *warning;
  EXPECT_FALSE(o.on_writers({{3, "cc", 100}, {1, "aa", 100}, {2, "bb", 50}}));  // same set
  EXPECT_FALSE(o.on_writers({{1, "aa", 100}}));                                 // resolved
  EXPECT_TRUE(o.on_writers({{1, "aa", 100}, {3, "cc", 100}}));                  // and again
}

TEST(CommandOwnership, AStrongerOperatorIsNoTie) {
  CommandOwnership o;
  EXPECT_FALSE(o.on_writers({{1, "aa", 100}, {2, "bb", 200}}));
  EXPECT_EQ(o.describe(2), "writer bb (strength 200)");
}

}  // namespace
}  // namespace pmesh::sip_bridge
