#include "app/simulation/integrators.h"

#include <stdexcept>

namespace spine {

std::unique_ptr<SimTK::Integrator> makeIntegrator(IntegratorKind kind, const SimTK::System& system,
                                                  double accuracy, double maxStep) {
  std::unique_ptr<SimTK::Integrator> integ;
  switch (kind) {
    case IntegratorKind::CPodes:
      integ = std::make_unique<SimTK::CPodesIntegrator>(system, SimTK::CPodes::BDF, SimTK::CPodes::Newton);
      break;
    case IntegratorKind::RungeKuttaMerson:
      integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
      break;
    case IntegratorKind::RungeKutta3:
      integ = std::make_unique<SimTK::RungeKutta3Integrator>(system);
      break;
    case IntegratorKind::SemiExplicitEuler2:
      integ = std::make_unique<SimTK::SemiExplicitEuler2Integrator>(system);
      break;
    case IntegratorKind::Cvode:   // not a Simbody integrator: app/simulation/cvode_stepper.h
      throw std::invalid_argument("makeIntegrator: cvode is not a Simbody integrator");
  }
  integ->setAccuracy(accuracy);
  if (maxStep > 0) integ->setMaximumStepSize(maxStep);
  integ->setInternalStepLimit(100000000);  // the limit counts per stepTo(); we never want it to bite
  return integ;
}

}  // namespace spine
