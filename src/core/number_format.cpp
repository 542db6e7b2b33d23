#include "grasp_in_clutter/core/number_format.h"

#include <cstdio>
#include <cstdlib>

namespace gic {

std::string formatExact(double value) {
  char buffer[32];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

}  // namespace gic
