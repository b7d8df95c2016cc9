// SUNDIALS' CVODE (variable-order BDF, Newton) driving the Simbody model directly: the state
// derivative is Simbody's (set time and Y, realize to Acceleration, read the Y derivative; free
// joints use Euler angles and locks are Weld mobilizers, so the model has no constraints and
// y' = f(t, y) is a plain ODE). What differs from Simbody's CPodes (the reference):
//   - the Newton matrix comes from StructuredJacobian (app/simulation/structured_jacobian.h):
//     ~87 derivative evaluations per Jacobian instead of 473, an 84 x 84 LU instead of 472 x 472;
//   - stepTo() does not end a step at the requested time: the state there is CVODE's
//     interpolating polynomial (dense output), so output rows and event checks cost no steps.
// SUNDIALS is linked statically with its symbols hidden (CMakeLists.txt): Simbody's math library
// carries its own older copy of SUNDIALS' vector functions under the same names.
#pragma once

#include <memory>
#include <string>

#include "app/simulation/stepper.h"

namespace spine {

class CvodeStepper : public Stepper {
 public:
  // accuracy: relative and absolute tolerance (states are O(1) in SI: m, rad, normalised z);
  // maxStep 0: no limit.
  CvodeStepper(Model& model, double accuracy, double maxStep);
  ~CvodeStepper() override;
  CvodeStepper(const CvodeStepper&) = delete;
  CvodeStepper& operator=(const CvodeStepper&) = delete;

  void initialize(const SimTK::State& s) override;
  void stepTo(double t) override;
  const SimTK::State& getState() const override;
  bool isSimulationOver() const override { return false; }
  std::string terminationReason() const override { return ""; }
  StepperStatistics statistics() const override;

  struct Impl;   // the SUNDIALS objects (kept out of this header)

 private:
  std::unique_ptr<Impl> m;
};

}  // namespace spine
