// Ours (replan.overlap_lead_factor): how long before an action's end its
// overlapped re-plan starts. A fixed lead is late whenever the machine is
// busier than when it was chosen, and each late re-plan leaves the robot on
// an older plan; so the lead follows the recent re-plans: `factor` times the
// 95th percentile of the last kHistory re-plan times, within
// [overlap_lead, overlap_lead_max]. Fed with charged times in a study, so
// that its runs do not depend on the machine.
#pragma once

#include <deque>

#include "grasp_in_clutter/core/planning/planner_options.h"

namespace gic
{

class AdaptiveLead
{
public:
  static constexpr int kHistory = 20;  // re-plans remembered

  explicit AdaptiveLead(const ReplanOptions& options);
  double lead() const { return lead_; }
  // One overlapped re-plan took `seconds` (charged, or wall on the robot).
  void record(double seconds);

private:
  double minimum_, maximum_, factor_;
  double lead_;
  std::deque<double> recent_;
};

}  // namespace gic
