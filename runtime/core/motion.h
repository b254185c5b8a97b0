// The equations of motion of the instationary mode of Hochkirch & Brandt (3.3, eq. (5)),
//   (M + A) (xdd - a_cp) = -B xd - C x + F_env,
// written for the runtime as a first-order ODE in the 12 states
//   positions  (x_E, y_E, z, phi, theta, psi)   track in E, heave, heel, pitch, yaw
//   velocities (u, v, w, p, q, r)               in frame A; p, q, r = rates of phi, theta, psi
// with the kinematics x_E' = u cos psi - v sin psi, y_E' = u sin psi + v cos psi, z' = w,
// phi' = p, theta' = q, psi' = r, and the dynamics
//   (M + A) nu' = F0 + f_cp(nu).
//
// The force model supplies everything on the right of eq. (5) (damping, restoring, weight,
// environment) and the added mass: its force is affine in the acceleration inputs
// udot..rdot, F = F0 - A nu', so F0 = Total(accelerations = 0) and A = -dF/d(udot..rdot) from
// the Jacobian columns of those inputs. M is the paper's rigid-body mass matrix.
//
// f_cp: the centripetal and Coriolis forces of the rigid body, because A is not an inertial
// frame: it turns with the yaw rate r about its z axis (Omega = (0, 0, r)). Derivation, with
// U = (u, v, w), omega = (p, q, r) (the body's angular velocity to first order in heel and
// pitch, which is how the paper's M treats it), r_G the CG and I_O the inertia tensor about O,
// all in A components:
//   inertial acceleration of O:     a_O   = U' + Omega x U
//   inertial angular acceleration:  alpha = omega' + Omega x omega
//   Newton about the CG:            F     = m [a_O + alpha x r_G + omega x (omega x r_G)]
//   Euler about O:                  M_O   = I_O alpha + omega x (I_O omega) + m r_G x a_O
// The terms in U' and omega' are exactly M * nu' with the paper's M (row by row: F_X = m u' +
// m zG q' - m yG r', ..., M_Z = -m yG u' + m xG v' + Izz r' - Izx p' - Izy q'); what remains is
//   c(nu) = [ m (Omega x U + (Omega x omega) x r_G + omega x (omega x r_G)) ;
//             I_O (Omega x omega) + omega x (I_O omega) + m r_G x (Omega x U) ]
// so that M nu' + c = F, i.e. M (nu' - a_cp) = F with M a_cp = -c = f_cp. In the horizontal
// plane (w = p = q = 0) this is the familiar
//   m (u' - r v - xG r^2 - yG r') = X,   m (v' + r u + xG r' - yG r^2) = Y,
//   Izz r' + m xG (v' + r u) - m yG (u' - r v) = N.
// Unlike the literal eq. (5) the runtime does not multiply a_cp by the added mass: the
// centripetal forces of the added mass (Munk moment, the (m + m_y) v r of MMG models, ...) are
// not (M + A) a_cp for an anisotropic A, so they belong in the hydrodynamic force module.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "runtime/core/force_model.h"
#include "runtime/core/mass_matrix.h"
#include "runtime/core/model_slots.h"

namespace vsl::rt {

// Which degrees of freedom move, in the order surge, sway, heave, roll, pitch, yaw. A held DOF
// keeps its velocity (its acceleration is zero); its position follows from the kinematics,
// so it stays put when its velocity is zero (e.g. a surge-sway-yaw manoeuvring study holds
// z, phi, theta with w = p = q = 0), and a held surge speed still advances the track.
using DofMask = std::array<bool, 6>;
inline constexpr DofMask kAllDofs = {true, true, true, true, true, true};

// Parses "all" or a comma-separated list of surge, sway, heave, roll, pitch, yaw.
bool ParseDofMask(std::string_view list, DofMask* mask, std::string* error);

// Called before every force evaluation (each Runge-Kutta stage) with the time, the 18-state
// of eq. (1) (positions, velocities, and the accelerations of the previous evaluation) and
// the model's input vector, which it may change (rudder, thrust, ...). The runtime writes the
// state slots after the call, so a law cannot override the motion itself. The input vector
// persists between calls: a law may write only what it changes.
using ControlLaw = std::function<void(double t, const double* state18, double* inputs)>;

// Like a ControlLaw, for the model's parameters: called before every force evaluation, after
// the control law, with the inputs as the model will see them (the state in its slots) and the
// parameter vector, which it may change (a crew that crosses the boat, sails trimmed during a
// tack: parameters that the VPP trims and a manoeuvre moves in time). The vector persists
// between calls. When set, every sample records the parameters as well.
using ParameterLaw = std::function<void(double t, const double* state18, const double* inputs, double* params)>;

// Called at the start of a run and after every accepted step, with the time and the 18-state
// at the end of the step (the accelerations of the latest evaluation). A sampled controller
// (a manoeuvre's rudder orders, an autopilot) decides here and holds its decision until the
// next call, as a digital one does; the control law, which runs at every evaluation, reads
// it. The stages of a step and rejected steps never reach it, so it needs no undoing.
using SampledControl = std::function<void(double t, const double* state18)>;

enum class AddedMassUpdate {
  kEveryEvaluation,  // A from the Jacobian at every evaluation (state-dependent added mass)
  kOnce,             // A from the Jacobian at the start only (constant coefficients; faster)
};

struct MotionProblem {
  const ForceModel* model = nullptr;  // not owned
  MassProperties mass;                // rigid body, in A about the origin
  std::vector<double> inputs;         // all inputs; state slots are overwritten by the runtime
  std::vector<double> params;         // empty = the model's defaults
  // x_E, y_E, z, phi, theta, psi, u, v, w, p, q, r (SI, rad).
  std::array<double, 12> initial_state{};
  DofMask free_dofs = kAllDofs;
  ControlLaw control_law;             // optional
  ParameterLaw parameter_law;         // optional
  SampledControl sampled_control;     // optional
  AddedMassUpdate added_mass_update = AddedMassUpdate::kEveryEvaluation;
  bool rigid_body_centripetal = true;  // include f_cp (switch off only for tests/comparisons)

  bool IsValid(std::string* error) const;
};

// f_cp(nu) = -c(nu) of the derivation above (generalized force, N and N*m in A).
Vector6d RigidBodyCentripetalForce(const MassProperties& props, const Vector6d& nu);

// Evaluates the ODE right-hand side. Holds working copies of the inputs, the Jacobian buffer
// and the mass matrix; not thread-safe.
class MotionEquations {
 public:
  explicit MotionEquations(const MotionProblem& problem);  // problem must be IsValid

  // At the initial state: checks that the model is affine in the accelerations (F(a) = F0 -
  // A a, compared at unit accelerations), that (M + A) is invertible on the free DOFs, and
  // evaluates A once for AddedMassUpdate::kOnce.
  bool Initialize(double t0, std::string* error);

  // y[12] -> ydot[12]. False, with a sentence naming time and variable, if a force, the added
  // mass or an acceleration is not finite, or (M + A) is singular.
  bool Evaluate(double t, const double* y, double* ydot, std::string* error);

  // The horizontal-plane manoeuvre, a ship's usual case: heave, roll and pitch held with
  // w = p = q = 0 at the start, so that z, phi and theta keep their initial values and only
  // these six states move. A stepper may then carry just them, half the work of all 12 for
  // the same numbers (EvaluatePlanar is Evaluate with the held states left out).
  static constexpr std::array<int, 6> kPlanarStates = {kX, kY, kPsi, kU, kV, kR};
  static constexpr std::array<int, 3> kPlanarDofs = {0, 1, 5};  // surge, sway, yaw
  bool planar() const { return planar_; }
  // y[6] -> ydot[6] in the order of kPlanarStates; only when planar(). The held states are
  // their initial values (so a caller mixing Evaluate and EvaluatePlanar passes them so).
  bool EvaluatePlanar(double t, const double* y6, double* ydot6, std::string* error);

  // Runs the problem's sampled control, if any, at an accepted state y[12].
  void Sample(double t, const double* y) {
    if (!problem_.sampled_control) return;
    for (int k = 0; k < 12; ++k) state18_[k] = y[k];
    problem_.sampled_control(t, state18_);
  }

  // Of the last Evaluate: the inputs given to the model (control law applied) and the
  // accelerations nu'.
  const std::vector<double>& inputs() const { return inputs_; }
  const std::vector<double>& params() const { return params_; }
  bool has_parameter_law() const { return static_cast<bool>(problem_.parameter_law); }
  Eigen::Map<const Vector6d> accelerations() const {
    return Eigen::Map<const Vector6d>(state18_ + 12);
  }
  const Matrix6d& added_mass() const { return added_; }
  const Matrix6d& mass_matrix() const { return mass_matrix_; }
  long evaluations() const { return evaluations_; }

 private:
  // Gaussian elimination with partial pivoting on the (at most 6 x 6) free block of M + A;
  // Eigen's general LU costs several times more than the whole force model at this size.
  struct SmallLu {
    double a[6][6];
    int pivot[6];
    int n = 0;
    bool Factor();  // false if singular
    void Solve(double* b) const;
  };

  // Evaluate (kPlanar = false, y of 12) and EvaluatePlanar (y of kPlanarStates) in one.
  template <bool kPlanar>
  bool EvaluateStates(double t, const double* y, double* ydot, std::string* error);
  // The model's inputs at time t and state18_ (control law, then the state slots).
  void PrepareInputs(double t);
  // The model's force F0 at t and state18_, checked finite.
  bool Force(double t, double* f, std::string* error);
  // The rest of EvaluateStates after the force: accelerations and derivatives. The general
  // path (every case but one) ...
  template <bool kPlanar>
  bool Accelerations(double t, const double* f, double* ydot, std::string* error);
  // ... and EvaluatePlanar's with constant added mass.
  bool PlanarAccelerations(double t, const double* f, double* ydot, std::string* error);
  bool ComputeAddedMass(double t, std::string* error);
  bool FactorFreeBlock();

  const MotionProblem& problem_;
  const ForceModel& model_;
  ForceModel::TotalFunction total_ = nullptr;  // model_.total_function()
  StateSlots slots_;
  std::vector<double> inputs_, params_, jac_;
  int cols_ = 0;
  Matrix6d mass_matrix_, added_;
  std::array<int, 6> free_{};
  int nfree_ = 0;
  SmallLu lu_;
  // (M + A)^-1 on the free block, zero elsewhere, for AddedMassUpdate::kOnce.
  double inverse_[6][6] = {};
  double rigid_body_[13] = {};  // m, CG, I_O (row by row), for the centripetal terms
  // What PlanarAccelerations needs, together in a few cache lines: the surge, sway, yaw block
  // of inverse_, and the mass and its moments (from rigid_body_) for the horizontal
  // centripetal terms.
  struct PlanarBlock {
    double inverse[3][3] = {};
    double m = 0.0, m_xg = 0.0, m_yg = 0.0;
    bool centripetal = true;
  };
  PlanarBlock planar_block_;
  // (input slot, state index) of the states the model reads, and the slots of udot..rdot.
  std::vector<std::pair<int, int>> state_slots_;
  std::vector<int> acceleration_slots_;
  long evaluations_ = 0;
  bool planar_ = false;
  // Eq. (1)'s 18-state of the latest evaluation or sample: the state and the accelerations.
  // What the control laws see. EvaluatePlanar writes only its six states into it; the held
  // ones stay as written by the constructor (their initial values), which every 12-state
  // Evaluate of a planar problem passes again.
  double state18_[18] = {};
};

}  // namespace vsl::rt
