#include "sotp/core/errors.h"

#include <cmath>
#include <cstdio>

namespace sotp {

std::string MessageNumber(double value, int significant) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.*g", significant, value);
  return buffer;
}

}  // namespace sotp
