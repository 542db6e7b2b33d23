#include "grasp_in_clutter/core/planning/adaptive_lead.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace gic
{

AdaptiveLead::AdaptiveLead(const ReplanOptions& options)
  : minimum_(options.overlap_lead),
    maximum_(std::max(options.overlap_lead, options.overlap_lead_max)),
    factor_(options.overlap_lead_factor),
    lead_(options.overlap_lead)
{
}

void AdaptiveLead::record(double seconds)
{
  if (!(factor_ > 0.0) || !std::isfinite(seconds)) return;
  recent_.push_back(seconds);
  if (static_cast<int>(recent_.size()) > kHistory) recent_.pop_front();
  std::vector<double> sorted(recent_.begin(), recent_.end());
  std::sort(sorted.begin(), sorted.end());
  const double p95 = sorted[static_cast<size_t>(std::ceil(0.95 * sorted.size())) - 1];
  lead_ = std::clamp(factor_ * p95, minimum_, maximum_);
}

}  // namespace gic
