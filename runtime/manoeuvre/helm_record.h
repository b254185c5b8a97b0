// The recording of a steered run (`vsl simulate --record FILE`, read back by `--replay FILE`):
// a CSV of every manual input with the simulated time it took effect,
//     t_s,input,value_deg
//     12.4,nudge_deg,1
//     80.2,order_deg,-13.25
//     95,autopilot_on,
// The times are written shortest-exact (they read back as the same doubles), so that the
// replay hands the helm each input at the very step it took effect at in the live run.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "runtime/manoeuvre/manual_helm.h"

namespace vsl::rt::manoeuvre {

std::string FormatHelmRecord(const std::vector<DatedHelmInput>& inputs);

// Reads a recording; `file` names it in messages. A malformed line, an unknown input or a time
// before the one above is an error located as "FILE:LINE: what is wrong".
bool ParseHelmRecord(std::string_view text, const std::string& file, std::vector<DatedHelmInput>* inputs,
                     std::string* error);

}  // namespace vsl::rt::manoeuvre
