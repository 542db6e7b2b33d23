#include <gtest/gtest.h>

#include "grasp_in_clutter/core/planning/adaptive_lead.h"

namespace gic
{
namespace
{

ReplanOptions leadOptions(double factor)
{
  ReplanOptions r;
  r.overlap_lead = 0.3;
  r.overlap_lead_max = 0.6;
  r.overlap_lead_factor = factor;
  return r;
}

TEST(AdaptiveLead, StartsAtTheLeastLeadAndFollowsTwiceTheRecentP95)
{
  AdaptiveLead lead(leadOptions(2.0));
  EXPECT_EQ(lead.lead(), 0.3);
  for (int i = 0; i < 19; ++i) lead.record(0.2);
  lead.record(0.25);
  EXPECT_DOUBLE_EQ(lead.lead(), 0.4);  // one slow re-plan in 20 is past the 95th percentile: 2 x 0.2
  lead.record(0.25);
  EXPECT_DOUBLE_EQ(lead.lead(), 0.5);  // two are not: 2 x 0.25
}

TEST(AdaptiveLead, StaysWithinItsBounds)
{
  AdaptiveLead lead(leadOptions(2.0));
  lead.record(0.05);
  EXPECT_EQ(lead.lead(), 0.3);  // fast re-plans: never below overlap_lead
  lead.record(2.0);
  EXPECT_EQ(lead.lead(), 0.6);  // a busy machine: never past overlap_lead_max
}

TEST(AdaptiveLead, ForgetsAllButTheLastTwentyReplans)
{
  AdaptiveLead lead(leadOptions(2.0));
  lead.record(0.28);
  for (int i = 0; i < AdaptiveLead::kHistory; ++i) lead.record(0.16);
  EXPECT_DOUBLE_EQ(lead.lead(), 0.32);  // the 0.28 s re-plan has gone out of the window
}

TEST(AdaptiveLead, FactorZeroKeepsTheLeadFixed)
{
  AdaptiveLead lead(leadOptions(0.0));
  lead.record(2.0);
  EXPECT_EQ(lead.lead(), 0.3);
}

}  // namespace
}  // namespace gic
