// A vessel's force functions as one expression graph, the compiler's half of a vessel (the
// runtime's half, the slots, is VesselFunctions of compiler/vessel.h): every module instance
// imported with its parameters and inputs renumbered into the vessel's slots, the sum of the
// active instances, the per-instance breakdown, the reported outputs, and the symbolic
// Jacobian of the sum. Internal to the compiler: CompiledVessel holds it.
#pragma once

#include <string>
#include <vector>

#include "compiler/graph.h"
#include "compiler/vessel.h"

namespace vsl {

struct VesselGraph {
  Graph graph;
  std::vector<int> total;         // 6 roots
  std::vector<int> per_instance;  // 6 roots per instance
  std::vector<int> report_roots;  // one per VesselFunctions::reports
  std::vector<int> jacobian;      // 6 x VesselFunctions::jacobian_cols(), row-major; -1 where not differentiated
  std::vector<bool> differentiated;  // by Jacobian column: whether Differentiate made it

  // The Jacobian of the total: the columns of these input slots (ascending) and of every
  // parameter in VesselFunctions::jacobian_params, in that order; the other input columns
  // hold -1. Appends the derivatives' nodes to the graph.
  void Differentiate(const VesselFunctions& f, const std::vector<int>& input_slots);
  // Everything Differentiate(f, input_slots) reads, as bytes, for the graph as it is now: the
  // whole graph (node by node), the total's roots and the columns. Equal texts give equal
  // graphs after Differentiate, node for node, so that the compiled-code cache can key the
  // Jacobian's code on this and a hit need not differentiate at all.
  std::string DerivativeKeyText(const VesselFunctions& f, const std::vector<int>& input_slots) const;

  // True when the Jacobian columns of these inputs (those of them the vessel has) read no
  // input and call no runtime function (CompiledVessel::JacobianIsConstantIn).
  bool JacobianIsConstantIn(const VesselFunctions& f, const std::vector<std::string>& input_names,
                            const std::vector<int>& moving_params) const;
};

// jacobian_params: qualified parameter names, or {"*"} for all of them. The Jacobian has all
// its columns.
bool BuildVesselFunctions(const Program& prog, const VesselDesc& vessel,
                          const std::vector<std::string>& jacobian_params, VesselFunctions* out,
                          VesselGraph* graph, Diagnostics& diags);

// BuildVesselFunctions without the Jacobian (VesselGraph::jacobian empty): the slots, the
// total, the breakdown and the reports. VesselGraph::Differentiate adds the columns a run needs.
bool BuildVesselGraph(const Program& prog, const VesselDesc& vessel, const std::vector<std::string>& jacobian_params,
                      VesselFunctions* out, VesselGraph* graph, Diagnostics& diags);

}  // namespace vsl
