#include <gtest/gtest.h>

#include <limits>

#include "grasp_in_clutter/core/base/robotiq_registers.h"

namespace gic
{
namespace
{

TEST(RobotiqRegisters, OpenIsZeroClosedIs255AndTheMappingGoesBothWays)
{
  const RobotiqOptions o;  // 2F-140
  EXPECT_EQ(positionByte(0.14, o), 0);
  EXPECT_EQ(positionByte(0.0, o), 255);
  EXPECT_EQ(positionByte(0.07, o), 128);  // 127.5 rounds up
  for (int b = 0; b <= 255; ++b)
    EXPECT_EQ(positionByte(openingFromByte(static_cast<std::uint8_t>(b), o), o), b) << "byte " << b;
  // One byte is 0.55 mm of opening.
  EXPECT_NEAR(openingFromByte(100, o) - openingFromByte(101, o), 0.14 / 255, 1e-12);
}

TEST(RobotiqRegisters, OpeningsOutsideTheStrokeAreClampedAndNaNOpens)
{
  const RobotiqOptions o;
  EXPECT_EQ(positionByte(0.5, o), 0);
  EXPECT_EQ(positionByte(-0.01, o), 255);
  EXPECT_EQ(positionByte(std::numeric_limits<double>::quiet_NaN(), o), 0);
}

// A gripper whose closed byte is not 255 (the 2F-85 closes at about 230).
TEST(RobotiqRegisters, TheBytesOfTheStrokeAreConfigurable)
{
  RobotiqOptions o;
  o.max_opening = 0.085;
  o.closed_byte = 230;
  EXPECT_EQ(positionByte(0.0, o), 230);
  EXPECT_EQ(positionByte(0.085, o), 0);
  EXPECT_NEAR(openingFromByte(255, o), 0.0, 1e-12);  // beyond closed is closed
}

// The planner's closing pushes until the fingers stall; the Robotiq does that
// when told to close fully with a low force.
TEST(RobotiqRegisters, AClosingClosesFullyAnOpeningGoesToItsPosition)
{
  const RobotiqOptions o;
  const std::uint8_t at_8cm = positionByte(0.08, o);
  EXPECT_EQ(commandByte(0.065, at_8cm, o), std::optional<std::uint8_t>(255)) << "closing";
  EXPECT_EQ(commandByte(0.12, at_8cm, o), std::optional<std::uint8_t>(positionByte(0.12, o))) << "opening";
  EXPECT_EQ(commandByte(0.0785, at_8cm, o), std::nullopt) << "within the threshold: the fingers' own position";
  EXPECT_EQ(commandByte(0.0815, at_8cm, o), std::nullopt);
  EXPECT_EQ(commandByte(std::numeric_limits<double>::quiet_NaN(), at_8cm, o), std::nullopt);
}

TEST(RobotiqRegisters, BadOptionsAreNamed)
{
  RobotiqOptions o;
  o.force = 300;
  try
  {
    validate(o);
    FAIL() << "a force of 300 passed";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("force"), std::string::npos) << e.what();
  }
  o = RobotiqOptions{};
  o.closed_byte = o.open_byte;
  EXPECT_THROW(validate(o), std::invalid_argument);
}

TEST(RobotiqRegisters, FaultsAreInWords)
{
  EXPECT_EQ(robotiqFaultText(0), "");
  EXPECT_NE(robotiqFaultText(0x0E).find("overcurrent"), std::string::npos);
  EXPECT_NE(robotiqFaultText(0x42), "");
}

// Written only on change and at most every 0.1 s; a change held back goes out
// at the first call after the period.
TEST(RobotiqRegisters, CommandsAreWrittenOnChangeAtMostTenTimesASecond)
{
  RobotiqCommandGate gate(0.1, 1.0);
  EXPECT_TRUE(gate.shouldWrite(10, 0.0));
  EXPECT_FALSE(gate.shouldWrite(10, 0.5)) << "unchanged";
  EXPECT_TRUE(gate.shouldWrite(11, 0.55));
  EXPECT_FALSE(gate.shouldWrite(12, 0.6)) << "too soon";
  EXPECT_TRUE(gate.shouldWrite(12, 0.66));
  int writes = 0;
  for (int i = 0; i < 100; ++i) writes += gate.shouldWrite(static_cast<std::uint8_t>(20 + i), 1.0 + i * 0.02);
  EXPECT_LE(writes, 21) << "a 50 Hz stream of changes is written at 10 Hz";
  EXPECT_GE(writes, 19);
  gate.forget();
  EXPECT_TRUE(gate.shouldWrite(119, 3.5));
  EXPECT_FALSE(gate.shouldWrite(119, 3.7));
  gate.forget();
  EXPECT_TRUE(gate.shouldWrite(119, 3.8)) << "after forget(), the same byte is written again";
}

// A write the driver's status does not echo (gPR) within resend_after was
// lost on the way: it goes out again; one that is echoed, or not yet due, does not.
TEST(RobotiqRegisters, AWriteTheStatusDoesNotEchoIsWrittenAgain)
{
  RobotiqCommandGate gate(0.1, 1.0);
  ASSERT_TRUE(gate.shouldWrite(255, 0.0));
  gate.echoed(0, 0.5);
  EXPECT_FALSE(gate.shouldWrite(255, 0.6)) << "not due yet: the status is slow";
  gate.echoed(0, 1.2);
  EXPECT_TRUE(gate.shouldWrite(255, 1.25)) << "lost: written again";
  gate.echoed(255, 2.5);
  EXPECT_FALSE(gate.shouldWrite(255, 2.6)) << "echoed: not written again";
  EXPECT_TRUE(gate.shouldWrite(0, 2.7)) << "a new byte still goes out";
}

TEST(RobotiqRegisters, ResendAfterMustOutlastTheWritePeriod)
{
  RobotiqOptions o;
  o.resend_after = o.min_write_period;
  EXPECT_THROW(validate(o), std::invalid_argument);
}

}  // namespace
}  // namespace gic
