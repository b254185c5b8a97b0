#include "runtime/core/butcher_tables.h"

#include <arkode/arkode_butcher_erk.h>

namespace vsl::rt::internal {
namespace {

ButcherTablePtr ClassicalRk4Table() {
  double c[4] = {0.0, 0.5, 0.5, 1.0};
  double a[16] = {0.0, 0.0, 0.0, 0.0,
                  0.5, 0.0, 0.0, 0.0,
                  0.0, 0.5, 0.0, 0.0,
                  0.0, 0.0, 1.0, 0.0};
  double b[4] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};
  return ButcherTablePtr(ARKodeButcherTable_Create(4, 4, 0, c, a, b, nullptr));
}

}  // namespace

ButcherTablePtr TableFor(IntegrationMethod method) {
  switch (method) {
    case IntegrationMethod::kRungeKutta4:
      return ClassicalRk4Table();
    case IntegrationMethod::kFehlberg45:
      return ButcherTablePtr(ARKodeButcherTable_LoadERK(ARKODE_FEHLBERG_6_4_5));
    case IntegrationMethod::kCashKarp45:
      return ButcherTablePtr(ARKodeButcherTable_LoadERK(ARKODE_CASH_KARP_6_4_5));
  }
  return nullptr;
}

}  // namespace vsl::rt::internal
