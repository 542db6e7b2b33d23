#include "grasp_in_clutter/core/planning/clutter_field.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

namespace gic
{

void ClutterField::build(const WorldModel& model, const WorldState& x, int target, double crossing)
{
  const TableSpec& table = model.scene().table;
  const double half = 0.5 * std::max(table.size_x, table.size_y) + kBeyondTable;
  n_ = static_cast<int>(std::ceil(2.0 * half / kCell)) + 1;
  origin_ = -0.5 * (n_ - 1) * kCell;
  const auto centre = [&](int k) { return origin_ + k * kCell; };

  // Cost per metre of each cell.
  std::vector<double> weight(n_ * n_, 1.0);
  for (int o = 0; o < model.objectCount(); ++o)
  {
    if (o == target) continue;
    const Eigen::Vector2d p = x.objects[o].position.head<2>();
    const double r = model.scene().objects[o].boundingRadius() + kClearance;
    const int i0 = std::max(0, static_cast<int>(std::floor((p.x() - r - origin_) / kCell)));
    const int i1 = std::min(n_ - 1, static_cast<int>(std::ceil((p.x() + r - origin_) / kCell)));
    const int j0 = std::max(0, static_cast<int>(std::floor((p.y() - r - origin_) / kCell)));
    const int j1 = std::min(n_ - 1, static_cast<int>(std::ceil((p.y() + r - origin_) / kCell)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        if (std::hypot(centre(i) - p.x(), centre(j) - p.y()) <= r) weight[index(i, j)] += crossing;
  }

  // Dijkstra from the target's cell over the 8 neighbours; a step costs its
  // length times the mean weight of its two cells.
  const Eigen::Vector2d t = x.objects[target].position.head<2>();
  const int ti = std::clamp(static_cast<int>(std::lround((t.x() - origin_) / kCell)), 0, n_ - 1);
  const int tj = std::clamp(static_cast<int>(std::lround((t.y() - origin_) / kCell)), 0, n_ - 1);
  std::vector<double> distance(n_ * n_, std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  distance[index(ti, tj)] = 0.0;
  open.push({0.0, index(ti, tj)});
  while (!open.empty())
  {
    const auto [d, c] = open.top();
    open.pop();
    if (d > distance[c]) continue;
    const int ci = c % n_, cj = c / n_;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di)
      {
        const int ni = ci + di, nj = cj + dj;
        if ((di == 0 && dj == 0) || ni < 0 || nj < 0 || ni >= n_ || nj >= n_) continue;
        const int nc = index(ni, nj);
        const double step = kCell * std::hypot(di, dj) * 0.5 * (weight[c] + weight[nc]);
        if (d + step < distance[nc]) distance[nc] = d + step, open.push({d + step, nc});
      }
  }
  // Less the open grid's (octile) distance: the same metric, so 0 in the open.
  detour_.assign(n_ * n_, 0.0);
  for (int j = 0; j < n_; ++j)
    for (int i = 0; i < n_; ++i)
    {
      const int a = std::abs(i - ti), b = std::abs(j - tj);
      const double open_distance = kCell * (std::max(a, b) + (std::sqrt(2.0) - 1.0) * std::min(a, b));
      detour_[index(i, j)] = std::max(0.0, distance[index(i, j)] - open_distance);
    }
}

double ClutterField::detour(const Eigen::Vector2d& p) const
{
  if (n_ == 0) return 0.0;
  // Beyond the grid, its border's value.
  const double u = std::clamp((p.x() - origin_) / kCell, 0.0, n_ - 1.0);
  const double v = std::clamp((p.y() - origin_) / kCell, 0.0, n_ - 1.0);
  const int i = std::min(static_cast<int>(u), n_ - 2), j = std::min(static_cast<int>(v), n_ - 2);
  const double fu = u - i, fv = v - j;
  return (1 - fu) * (1 - fv) * detour_[index(i, j)] + fu * (1 - fv) * detour_[index(i + 1, j)] +
         (1 - fu) * fv * detour_[index(i, j + 1)] + fu * fv * detour_[index(i + 1, j + 1)];
}

}  // namespace gic
