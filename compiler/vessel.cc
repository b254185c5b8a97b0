#include "compiler/vessel_graph.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "compiler/graph.h"
#include "compiler/interpreter.h"

namespace vsl {

int VesselFunctions::FindInput(const std::string& name) const {
  for (size_t i = 0; i < inputs.size(); ++i)
    if (inputs[i].name == name) return static_cast<int>(i);
  return -1;
}

int VesselFunctions::FindParam(const std::string& name) const {
  for (size_t i = 0; i < params.size(); ++i)
    if (params[i].name == name) return static_cast<int>(i);
  return -1;
}

bool VesselGraph::JacobianIsConstantIn(const VesselFunctions& f, const std::vector<std::string>& input_names,
                                       const std::vector<int>& moving_params) const {
  const int cols = f.jacobian_cols();
  // A column Differentiate did not make is made in a copy: this graph, and the code compiled
  // from it, stay as they are.
  std::unique_ptr<Graph> scratch;
  std::vector<int> roots;
  for (const auto& name : input_names) {
    int slot = f.FindInput(name);
    if (slot < 0) continue;
    if (slot < static_cast<int>(differentiated.size()) && differentiated[slot]) {
      for (int row = 0; row < 6; ++row) roots.push_back(jacobian[row * cols + slot]);
      continue;
    }
    if (!scratch) scratch = std::make_unique<Graph>(graph);
    for (int id : scratch->Derivative(total, scratch->Input(slot))) roots.push_back(id);
  }
  const Graph& g = scratch ? *scratch : graph;
  for (int id : g.Cone(roots)) {
    const Node& n = g.node(id);
    if (n.op == Op::kInput || n.op == Op::kExtern) return false;
    if (n.op == Op::kParam && std::find(moving_params.begin(), moving_params.end(), n.index) != moving_params.end())
      return false;
  }
  return true;
}

std::string NativeExternName(const std::string& instance, const std::string& component) {
  return "native:" + instance + ":" + component;
}

bool VesselFunctions::CheckParam(int slot, double value_si, std::string* error) const {
  const ParamSlot& p = params.at(static_cast<size_t>(slot));
  if (!p.enum_values.empty() && value_si != std::floor(value_si)) {
    // The index of an enum's value: any other number would match none of them.
    *error = p.name + " is one of " + p.enum_name + "'s values, given by name in a file; " + std::to_string(value_si) +
             " is the index of none";
    return false;
  }
  *error = ValueProblem(p.name, value_si, p.unit_text, p.unit_factor, p.valid);
  return error->empty();
}

bool VesselFunctions::CheckInput(int slot, double value_si, std::string* error) const {
  const InputSlot& in = inputs.at(static_cast<size_t>(slot));
  *error = ValueProblem(in.name, value_si, in.unit_text, in.unit_factor, in.valid);
  return error->empty();
}

bool VesselFunctions::CheckValue(const std::string& name, double value_si, std::string* error) const {
  if (int p = FindParam(name); p >= 0) return CheckParam(p, value_si, error);
  if (int i = FindInput(name); i >= 0) return CheckInput(i, value_si, error);
  *error = "'" + name + "' is neither a parameter nor an input of this vessel";
  return false;
}

bool VesselFunctions::CheckParams(const std::vector<double>& values, std::string* error) const {
  for (size_t i = 0; i < params.size() && i < values.size(); ++i)
    if (!CheckParam(static_cast<int>(i), values[i], error)) return false;
  error->clear();
  return true;
}

std::vector<double> ParamValues(const VesselDesc& vessel, const std::map<std::string, double>& overrides) {
  std::vector<double> all;
  for (const auto& inst : vessel.instances) {
    const CheckedModule& m = *inst.module;
    std::vector<double> local(m.params.size(), 0.0);
    for (size_t i = 0; i < m.params.size(); ++i) {
      auto it = overrides.find(inst.name + "." + m.params[i].name);
      if (it != overrides.end()) {
        local[i] = it->second;
      } else if (!std::isnan(inst.bound[i])) {
        local[i] = inst.bound[i];
      } else if (m.params[i].default_node >= 0) {
        // A default may read earlier parameters of the same instance.
        Interpreter interp(*m.graph, {m.params[i].default_node}, {});
        interp.Run(nullptr, local.data(), &local[i]);
      } else {
        local[i] = std::nan("");
      }
    }
    all.insert(all.end(), local.begin(), local.end());
  }
  return all;
}

bool BuildVesselFunctions(const Program& prog, const VesselDesc& vessel,
                          const std::vector<std::string>& jacobian_params, VesselFunctions* out,
                          VesselGraph* graph, Diagnostics& diags) {
  if (!BuildVesselGraph(prog, vessel, jacobian_params, out, graph, diags)) return false;
  std::vector<int> every_input;
  for (size_t i = 0; i < out->inputs.size(); ++i) every_input.push_back(static_cast<int>(i));
  graph->Differentiate(*out, every_input);
  return true;
}

bool BuildVesselGraph(const Program& prog, const VesselDesc& vessel, const std::vector<std::string>& jacobian_params,
                      VesselFunctions* out, VesselGraph* graph, Diagnostics& diags) {
  (void)prog;
  VesselFunctions& vf = *out;
  VesselGraph& vg = *graph;
  int errors = diags.error_count();
  const int zero = vg.graph.Const(0);
  int total[6] = {zero, zero, zero, zero, zero, zero};
  for (const auto& inst : vessel.instances) {
    const CheckedModule& m = *inst.module;
    std::vector<int> input_map, param_map;
    for (const auto& in : m.inputs) {
      int slot = vf.FindInput(in.name);
      if (slot < 0) {
        vf.inputs.push_back(in);
        slot = static_cast<int>(vf.inputs.size()) - 1;
      } else if (vf.inputs[slot].dim == in.dim && vf.inputs[slot].kind == in.kind) {
        // An input valid for the vessel is valid for every module that reads it.
        vf.inputs[slot].valid.Intersect(in.valid);
      } else {
        Diagnostic d;
        d.range = in.range;
        d.message = "input '" + in.name + "' is " + InputKindName(in.kind) + " " + in.dim.ToString() +
                    " in module '" + m.name + "' but " + InputKindName(vf.inputs[slot].kind) + " " +
                    vf.inputs[slot].dim.ToString() + " in another module of vessel '" + vessel.name + "'";
        d.notes.emplace_back(vf.inputs[slot].range, "the other declaration is here");
        diags.Report(d);
      }
      input_map.push_back(slot);
    }
    for (const auto& p : m.params) {
      ParamSlot slot = p;
      slot.name = inst.name + "." + p.name;
      slot.default_node = -1;
      param_map.push_back(static_cast<int>(vf.params.size()));
      vf.params.push_back(slot);
    }
    std::vector<int> roots(m.generalized, m.generalized + 6);
    for (const auto& r : m.reports) roots.push_back(r.node);
    // A native module's runtime functions are each instance's own (the library's context is
    // made from the instance's parameters): "native:<instance>:F_X".
    std::map<std::string, std::string> extern_names;
    if (m.native)
      for (const std::string& name : m.native->extern_names)
        extern_names[name] = NativeExternName(inst.name, name.substr(name.rfind(':') + 1));
    std::vector<int> mapped = vg.graph.Import(*m.graph, roots, input_map, param_map, extern_names);
    for (int k = 0; k < 6; ++k) {
      vg.per_instance.push_back(mapped[k]);
      if (inst.active) total[k] = vg.graph.Add(total[k], mapped[k]);
    }
    for (size_t r = 0; r < m.reports.size(); ++r) {
      ReportSlot slot = m.reports[r];
      slot.name = inst.name + "." + m.reports[r].name;
      slot.node = -1;  // a module's node: the vessel's is VesselGraph::report_roots
      vf.reports.push_back(slot);
      vg.report_roots.push_back(mapped[6 + r]);
    }
    vf.instance_names.push_back(inst.name);
    vf.instance_active.push_back(inst.active);
  }
  vg.total.assign(total, total + 6);
  vf.param_values = ParamValues(vessel, {});

  for (const auto& name : jacobian_params) {
    if (name == "*") {
      vf.jacobian_params.clear();
      for (size_t i = 0; i < vf.params.size(); ++i) vf.jacobian_params.push_back(static_cast<int>(i));
      break;
    }
    int slot = vf.FindParam(name);
    if (slot < 0) {
      diags.Error(vessel.range, "vessel '" + vessel.name + "' has no parameter '" + name + "'");
      continue;
    }
    vf.jacobian_params.push_back(slot);
  }
  return diags.error_count() == errors;
}

void VesselGraph::Differentiate(const VesselFunctions& f, const std::vector<int>& input_slots) {
  const size_t cols = static_cast<size_t>(f.jacobian_cols());
  jacobian.assign(6 * cols, -1);
  differentiated.assign(cols, false);
  // Forward mode, one pass per column, in column order; the passes share nodes through
  // hash-consing. Which columns, and in which order, decides the node ids (and so the code):
  // DerivativeKeyText must say all of it.
  auto put = [&](size_t col, const std::vector<int>& d) {
    for (size_t row = 0; row < 6; ++row) jacobian[row * cols + col] = d[row];
    differentiated[col] = true;
  };
  for (int slot : input_slots) put(static_cast<size_t>(slot), graph.Derivative(total, graph.Input(slot)));
  for (size_t k = 0; k < f.jacobian_params.size(); ++k)
    put(f.inputs.size() + k, graph.Derivative(total, graph.Param(f.jacobian_params[k])));
}

std::string VesselGraph::DerivativeKeyText(const VesselFunctions& f, const std::vector<int>& input_slots) const {
  std::string out = "vsl derivatives 1";
  auto put = [&out](const auto& x) { out.append(reinterpret_cast<const char*>(&x), sizeof x); };
  // The whole graph, not the cones of the total: a derivative's nodes are shared by
  // hash-consing with whatever the graph already holds, and their ids (so the order of a
  // commutative operation's operands in the code) depend on it.
  put(graph.size());
  for (int id = 0; id < graph.size(); ++id) {
    const Node& n = graph.node(id);
    put(n.op), put(n.a), put(n.b), put(n.c), put(n.value), put(n.index), put(n.partial);
    if (n.op == Op::kExtern || n.op == Op::kExternPartial) {
      std::vector<int> args = graph.ExternArgs(n);
      put(args.size());
      for (int k : args) put(k);
    }
  }
  put(total.size());
  for (int r : total) put(r);
  put(f.inputs.size());
  put(input_slots.size());
  for (int slot : input_slots) put(slot);
  put(f.jacobian_params.size());
  for (int p : f.jacobian_params) put(p);
  return out;
}

}  // namespace vsl
