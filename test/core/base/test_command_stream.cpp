// The command thread's state machine (core/base/command_stream.h), stepped on
// a clock of the test's own: each order's commands, tick by tick.
#include <gtest/gtest.h>

#include "grasp_in_clutter/core/base/command_stream.h"

namespace gic
{
namespace
{

constexpr double kCoastLimit = 2.0;
const Eigen::Vector4d kU(0.04, -0.02, 0.1, 0.0);
const Eigen::Vector4d kNext(0.02, 0.02, 0.0, -0.01);

StreamOrder order(StreamOrder::Kind kind, std::uint64_t serial, double until = 0.0,
                  const Eigen::Vector4d& command = kU, const Eigen::Vector4d& follow_up = kNext)
{
  StreamOrder o;
  o.kind = kind;
  o.serial = serial;
  o.until = until;
  o.command = command;
  o.follow_up = follow_up;
  return o;
}

void expectSends(CommandStream& s, double now, const Eigen::Vector4d& u, bool stop = false, bool tracked = true)
{
  const auto sent = s.tick(now, stop, tracked);
  ASSERT_TRUE(sent.has_value()) << "at " << now << " s";
  EXPECT_TRUE(sent->isApprox(u, 1e-12) || (sent->isZero() && u.isZero())) << "at " << now << " s: " << sent->transpose();
}

void expectSilent(CommandStream& s, double now, bool stop = false, bool tracked = true)
{
  EXPECT_FALSE(s.tick(now, stop, tracked).has_value()) << "at " << now << " s";
}

TEST(CommandStream, SendsNothingBeforeItsFirstOrder)
{
  CommandStream s(kCoastLimit);
  expectSilent(s, 0.0);
}

TEST(CommandStream, AHoldSendsItsCommandUntilItsEndThenNothing)
{
  CommandStream s(kCoastLimit);
  s.take(order(StreamOrder::Kind::kHold, 1, 1.0));
  for (double t = 0.0; t < 1.0; t += 0.02) expectSends(s, t, kU);
  expectSilent(s, 1.0);
  expectSilent(s, 1.5);  // run out: nothing until the next order
}

TEST(CommandStream, AHoldIsWatchedByThePlansThreadNotTheStream)
{
  CommandStream s(kCoastLimit);
  s.take(order(StreamOrder::Kind::kHold, 1, 1.0));
  expectSends(s, 0.5, kU, /*stop=*/true, /*tracked=*/false);
}

TEST(CommandStream, ACoastRunsItsCommandThenSlowsTheFollowUpToNoneAtTheLimitThenZeroesOnce)
{
  CommandStream s(kCoastLimit);
  s.take(order(StreamOrder::Kind::kCoast, 1, 1.0));
  expectSends(s, 0.9, kU);
  expectSends(s, 1.0, kNext);  // the action's end: the follow-up at its own speed
  expectSends(s, 1.5, kNext * 0.75);
  expectSends(s, 2.5, kNext * 0.25);
  expectSends(s, 3.0, Eigen::Vector4d::Zero());  // at the limit: none
  expectSends(s, 3.01, Eigen::Vector4d::Zero()); // past it: the zero of a hung planner
  expectSilent(s, 3.05);                         // once
}

TEST(CommandStream, AStopOrAnUntrackedRobotZeroesACoastAtOnceAndOnce)
{
  for (const bool stop : {true, false})
  {
    CommandStream s(kCoastLimit);
    s.take(order(StreamOrder::Kind::kCoast, 1, 1.0));
    expectSends(s, 0.2, kU);
    expectSends(s, 0.3, Eigen::Vector4d::Zero(), stop, /*tracked=*/stop);  // one or the other
    expectSilent(s, 0.32);  // tracked again, no stop: it stays silent until the next order
  }
}

TEST(CommandStream, AZeroIsSentOnce)
{
  CommandStream s(kCoastLimit);
  s.take(order(StreamOrder::Kind::kHold, 1, 5.0));
  expectSends(s, 0.0, kU);
  s.take(order(StreamOrder::Kind::kZero, 2));
  expectSends(s, 0.01, Eigen::Vector4d::Zero());
  expectSilent(s, 0.02);
}

TEST(CommandStream, NoneSilencesTheStreamAtOnce)
{
  CommandStream s(kCoastLimit);
  s.take(order(StreamOrder::Kind::kCoast, 1, 1.0));
  expectSends(s, 1.2, kNext * 0.9);
  s.take(order(StreamOrder::Kind::kNone, 2));
  expectSilent(s, 1.21);
}

TEST(CommandStream, TheSameOrderAgainChangesOnlyItsFollowUp)
{
  CommandStream s(kCoastLimit);
  s.take(order(StreamOrder::Kind::kCoast, 1, 1.0));
  s.take(order(StreamOrder::Kind::kCoast, 1, 1.0, kU, -kNext));
  expectSends(s, 1.0, -kNext);
  // A zero already sent stays sent: a late follow-up does not revive the stream.
  expectSends(s, 1.1, Eigen::Vector4d::Zero(), /*stop=*/true);
  s.take(order(StreamOrder::Kind::kCoast, 1, 1.0, kU, kNext));
  expectSilent(s, 1.12);
  // A new order does.
  s.take(order(StreamOrder::Kind::kCoast, 2, 2.0));
  expectSends(s, 1.14, kU);
}

}  // namespace
}  // namespace gic
