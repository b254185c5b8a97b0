// The writer of an instationary run's time series: a row per output sample, the states from
// the runtime (z_m, phi_deg, ...), the controls in the units they were declared in (an angle
// in degrees, a dimensionless control as a plain number: "thruster", not "thruster_1"), on
// request every module's forces and outputs, and a `partial` column when a signal stopped it.
#pragma once

#include "runtime/base/table.h"
#include "study/instationary_run.h"
#include "study/vessel_setup.h"

namespace vsl::study {

base::Table SeriesTable(const InstationaryRun& run, const LoadedVessel& v, bool module_forces);

// A sailing yacht's series (IsSailingYacht) gains the columns a sailor reads, after the
// controls (which hold rudder_deg and twa_deg): heading_deg (psi), heel_deg (phi), leeway_deg
// (atan2(v, u)), vs_kn (|(u, v)|), awa_deg and aws_ms (the apparent wind the rig reports, its
// `awa` and `aws_ms` outputs: at the sail plan's centre, in the heeled plane normal to the
// mast, with the wind gradient and the boat's rotation; without them, the true wind at 10 m
// less the boat's (u, v) in the horizontal plane), and vmg_kn (u cos twa + v sin twa, the
// speed towards the true wind, as VppPoint: positive upwind).
void AddSailingColumns(const InstationaryRun& run, const LoadedVessel& v, base::Table* table);

}  // namespace vsl::study
