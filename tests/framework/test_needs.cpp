#include "thicket/framework/needs.hpp"

#include <gtest/gtest.h>

namespace thicket {
namespace {

TEST(Needs, DescribesTheFlagsInDeclarationOrder) {
  EXPECT_EQ(Needs().describe(), "nothing");
  EXPECT_EQ((Need::contacts | Need::positions).describe(), "positions, contacts");
  EXPECT_EQ((Need::stress | Need::velocities | Need::contacts | Need::positions).describe(),
            "positions, velocities, contacts, stress");
}

}  // namespace
}  // namespace thicket
