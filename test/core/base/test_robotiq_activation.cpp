// The Robotiq 2F's activation from the driver's status alone
// (core/base/robotiq_activation.h), on a clock of the test's own.
#include <gtest/gtest.h>

#include "grasp_in_clutter/core/base/robotiq_activation.h"

namespace gic
{
namespace
{

using Write = RobotiqActivation::Write;

RobotiqStatus status(int gACT, int gSTA, int gFLT = 0)
{
  return {static_cast<std::uint8_t>(gACT), static_cast<std::uint8_t>(gSTA), static_cast<std::uint8_t>(gFLT)};
}

TEST(RobotiqActivation, WritesNothingBeforeTheFirstStatus)
{
  RobotiqActivation a(10.0);
  EXPECT_EQ(a.write(), Write::kNothing);
  EXPECT_FALSE(a.active());
}

TEST(RobotiqActivation, AnActiveGripperIsLeftAsItIs)
{
  RobotiqActivation a(10.0);
  a.onStatus(status(1, 3), 0.0);
  EXPECT_TRUE(a.active());
  EXPECT_EQ(a.write(), Write::kNothing);
}

TEST(RobotiqActivation, AGripperInResetIsActivatedAtOnce)
{
  RobotiqActivation a(10.0);
  a.onStatus(status(0, 0), 0.0);
  EXPECT_EQ(a.write(), Write::kActivate);
  a.onStatus(status(1, 1), 0.5);  // activation in progress
  EXPECT_EQ(a.write(), Write::kActivate);
  a.onStatus(status(1, 3), 2.0);
  EXPECT_TRUE(a.active());
  EXPECT_EQ(a.write(), Write::kNothing);
}

// The reset is written, and kept as the latest write, until the status shows
// it: the driver sends only the latest command, so an activation written
// before would overwrite the reset.
TEST(RobotiqActivation, TheResetIsHeldUntilTheStatusShowsIt)
{
  RobotiqActivation a(10.0);
  a.onStatus(status(1, 1), 0.0);  // at rACT 1, not active: it needs the 0 -> 1 edge
  EXPECT_EQ(a.write(), Write::kReset);
  a.onStatus(status(1, 1), 0.46);  // the driver has not sent it yet
  EXPECT_EQ(a.write(), Write::kReset);
  a.onStatus(status(0, 1), 0.92);  // gACT 0, but gSTA not yet 0
  EXPECT_EQ(a.write(), Write::kReset);
  a.onStatus(status(0, 0), 1.38);
  EXPECT_EQ(a.write(), Write::kActivate);
  a.onStatus(status(1, 3), 3.0);
  EXPECT_TRUE(a.active());
}

// A major fault at start-up (0x0D: the activation was obstructed; 0x0F: an
// automatic release) is cleared by a reset and a new activation.
TEST(RobotiqActivation, AMajorFaultAtStartUpIsResetAndActivated)
{
  for (const int fault : {0x0D, 0x0F})
  {
    RobotiqActivation a(10.0);
    a.onStatus(status(1, 3, fault), 0.0);  // gSTA 3 with a major fault is not active
    EXPECT_FALSE(a.active()) << fault;
    EXPECT_EQ(a.write(), Write::kReset) << fault;
    a.onStatus(status(0, 0), 0.5);
    a.onStatus(status(1, 3), 2.0);
    EXPECT_TRUE(a.active()) << fault;
  }
}

TEST(RobotiqActivation, AMajorFaultWhileActivatingFailsNamingIt)
{
  RobotiqActivation a(10.0);
  a.onStatus(status(0, 0), 0.0);
  a.onStatus(status(1, 1, 0x0D), 1.0);
  EXPECT_FALSE(a.active());
  EXPECT_EQ(a.write(), Write::kNothing);
  EXPECT_NE(a.failure().find("faulted while activating"), std::string::npos) << a.failure();
  EXPECT_NE(a.failure().find("0x0D"), std::string::npos) << a.failure();
  EXPECT_NE(a.failure().find("obstructs the fingers"), std::string::npos) << a.failure();
}

TEST(RobotiqActivation, AMinorFaultWhileActivatingIsWaitedOut)
{
  RobotiqActivation a(10.0);
  a.onStatus(status(0, 0), 0.0);
  a.onStatus(status(1, 1, 0x05), 0.5);  // a command came before the activation ended
  EXPECT_TRUE(a.failure().empty());
  a.onStatus(status(1, 3), 2.0);
  EXPECT_TRUE(a.active());
}

TEST(RobotiqActivation, AGripperThatNeverActivatesFailsAtTheTimeOut)
{
  RobotiqActivation a(10.0);
  a.onStatus(status(0, 0), 0.0);
  a.onStatus(status(1, 1), 9.9);
  EXPECT_TRUE(a.failure().empty());
  a.onStatus(status(1, 1), 10.1);
  EXPECT_NE(a.failure().find("did not activate within 10.0 s"), std::string::npos) << a.failure();
  EXPECT_NE(a.failure().find("gSTA 1"), std::string::npos) << a.failure();
  EXPECT_EQ(a.write(), Write::kNothing);
}

TEST(RobotiqActivation, AResetTheStatusNeverShowsFailsAtTheTimeOut)
{
  RobotiqActivation a(2.0);
  a.onStatus(status(1, 1), 0.0);
  a.onStatus(status(1, 1), 2.5);
  EXPECT_NE(a.failure().find("did not reset within 2.0 s"), std::string::npos) << a.failure();
}

}  // namespace
}  // namespace gic
