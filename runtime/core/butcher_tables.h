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

// Classical RK4 (Kutta 1901: c = (0, 1/2, 1/2, 1), b = (1/6, 1/3, 1/3, 1/6)), or ARKODE's
// ARKODE_FEHLBERG_6_4_5 / ARKODE_CASH_KARP_6_4_5. Null if out of memory.
ButcherTablePtr TableFor(IntegrationMethod method);

}  // namespace vsl::rt::internal
