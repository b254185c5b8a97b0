#include "runtime/core/butcher_tables.h"

#include <arkode/arkode_butcher_erk.h>

namespace vsl::rt::internal {
namespace {

ButcherTablePtr ClassicalRk4Table() {
  using T = ClassicalRk4;
  double c[4], a[16], b[4];
  for (int i = 0; i < T::kStages; ++i) {
    c[i] = T::c[i];
    b[i] = T::b[i];
    for (int j = 0; j < T::kStages; ++j) a[4 * i + j] = T::a[i][j];
  }
  return ButcherTablePtr(ARKodeButcherTable_Create(T::kStages, 4, 0, c, a, b, nullptr));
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
