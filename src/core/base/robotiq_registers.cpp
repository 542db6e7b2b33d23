#include "grasp_in_clutter/core/base/robotiq_registers.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gic
{

void validate(const RobotiqOptions& o)
{
  auto byte = [](int v, const char* name)
  {
    if (v < 0 || v > 255) throw std::invalid_argument(std::string(name) + " must be a byte (0..255)");
  };
  byte(o.open_byte, "open_byte");
  byte(o.closed_byte, "closed_byte");
  byte(o.speed, "speed");
  byte(o.force, "force");
  if (o.open_byte == o.closed_byte) throw std::invalid_argument("open_byte and closed_byte must differ");
  if (!(o.max_opening > 0)) throw std::invalid_argument("max_opening must be positive");
  if (!(o.min_write_period > 0)) throw std::invalid_argument("min_write_period must be positive");
  if (!(o.resend_after > o.min_write_period))
    throw std::invalid_argument("resend_after must be longer than min_write_period");
  if (!(o.close_threshold > 0)) throw std::invalid_argument("close_threshold must be positive");
  if (!(o.activation_timeout > 0)) throw std::invalid_argument("activation_timeout must be positive");
}

std::uint8_t positionByte(double opening, const RobotiqOptions& o)
{
  const double fraction_open = std::clamp(std::isfinite(opening) ? opening / o.max_opening : 1.0, 0.0, 1.0);
  const double byte = o.closed_byte + fraction_open * (o.open_byte - o.closed_byte);
  return static_cast<std::uint8_t>(std::lround(byte));
}

double openingFromByte(std::uint8_t position, const RobotiqOptions& o)
{
  const double fraction_open = (position - o.closed_byte) / static_cast<double>(o.open_byte - o.closed_byte);
  return std::clamp(fraction_open, 0.0, 1.0) * o.max_opening;
}

std::optional<std::uint8_t> commandByte(double requested_opening, std::uint8_t position, const RobotiqOptions& o)
{
  if (!std::isfinite(requested_opening)) return std::nullopt;
  const double fingers = openingFromByte(position, o);
  if (requested_opening < fingers - o.close_threshold) return static_cast<std::uint8_t>(o.closed_byte);
  if (requested_opening > fingers + o.close_threshold) return positionByte(requested_opening, o);
  return std::nullopt;
}

bool robotiqFaultNeedsReset(std::uint8_t fault)
{
  return fault >= 0x0A;
}

std::string robotiqFaultText(std::uint8_t fault)
{
  switch (fault)
  {
    case 0x00: return "";
    case 0x05: return "action delayed: the activation must be completed first";
    case 0x07: return "the activation bit must be set first";
    case 0x08: return "maximum operating temperature exceeded: let it cool down";
    case 0x09: return "no communication for at least 1 s";
    case 0x0A: return "under the minimum operating voltage";
    case 0x0B: return "automatic release in progress";
    case 0x0C: return "internal fault: contact Robotiq support";
    case 0x0D: return "activation fault: check that nothing obstructs the fingers";
    case 0x0E: return "overcurrent triggered";
    case 0x0F: return "automatic release completed";
    default: return "unknown fault code";
  }
}

bool RobotiqCommandGate::shouldWrite(std::uint8_t position, double now)
{
  if (last_ && *last_ == position) return false;
  if (now - last_at_ < period_) return false;
  last_ = position;
  last_at_ = now;
  return true;
}

void RobotiqCommandGate::echoed(std::uint8_t requested, double now)
{
  if (last_ && requested != *last_ && now - last_at_ >= resend_after_) last_.reset();
}

}  // namespace gic
