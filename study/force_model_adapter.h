// CompiledForceModel: a compiled vessel (compiler/) seen through the runtime's ForceModel
// interface (runtime/core/force_model.h). This is the one place where the two meet.
#pragma once

#include "compiler/compiler.h"
#include "runtime/core/force_model.h"

namespace vsl::study {

class CompiledForceModel final : public rt::ForceModel {
 public:
  explicit CompiledForceModel(const CompiledVessel& vessel);
  const rt::ForceModelInfo& Info() const override { return info_; }
  void Total(const double* in, const double* p, double* out) const override { v_.Total(in, p, out); }
  void PerInstance(const double* in, const double* p, double* out) const override { v_.PerInstance(in, p, out); }
  void Jacobian(const double* in, const double* p, double* out) const override { v_.Jacobian(in, p, out); }
  // The vessel's Partials, compiled for the accelerations (kAccelerationInputs) by LoadVessel.
  bool AccelerationJacobian(const double* in, const double* p, double* out) const override {
    if (v_.partial_columns() != 6) return false;
    v_.Partials(in, p, out);
    return true;
  }
  TotalFunction total_function() const override { return v_.native_total(); }
  const CompiledVessel& vessel() const { return v_; }

 private:
  const CompiledVessel& v_;
  rt::ForceModelInfo info_;
};

}  // namespace vsl::study
