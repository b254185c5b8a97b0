// Internal to runtime/core: the Butcher tables of the integration methods (integrator.h), as
// ARKODE's table objects, shared by both steppers so that they integrate the same scheme.
#pragma once

#include <memory>

#include <arkode/arkode_butcher.h>

#include "runtime/core/integrator.h"

namespace vsl::rt::internal {

struct ButcherTableDeleter {
  void operator()(ARKodeButcherTable b) const { ARKodeButcherTable_Free(b); }
};
using ButcherTablePtr = std::unique_ptr<ARKodeButcherTableMem, ButcherTableDeleter>;

// Classical RK4 (Kutta 1901), also as constants for the runtime's loop.
struct ClassicalRk4 {
  static constexpr int kStages = 4;
  static constexpr double c[4] = {0.0, 0.5, 0.5, 1.0};
  static constexpr double a[4][4] = {{0.0, 0.0, 0.0, 0.0},
                                     {0.5, 0.0, 0.0, 0.0},
                                     {0.0, 0.5, 0.0, 0.0},
                                     {0.0, 0.0, 1.0, 0.0}};
  static constexpr double b[4] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};
};

// ClassicalRk4, or ARKODE's ARKODE_FEHLBERG_6_4_5 / ARKODE_CASH_KARP_6_4_5. Null if out of
// memory.
ButcherTablePtr TableFor(IntegrationMethod method);

}  // namespace vsl::rt::internal
