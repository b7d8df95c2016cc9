#include "app/simulation/simbody_stepper.h"

#include "app/model/model.h"
#include "app/simulation/cvode_stepper.h"
#include "app/simulation/integrators.h"

namespace spine {

SimbodyStepper::SimbodyStepper(const SimTK::System& system, std::unique_ptr<SimTK::Integrator> integrator)
    : m_integ(std::move(integrator)), m_stepper(system, *m_integ) {}

void SimbodyStepper::initialize(const SimTK::State& s) {
  if (m_started) {
    m_before.steps += m_integ->getNumStepsTaken();
    m_before.evaluations += m_integ->getNumRealizations();
  }
  m_stepper.initialize(s);
  m_started = true;
}

std::string SimbodyStepper::terminationReason() const {
  return m_integ->getTerminationReasonString(m_integ->getTerminationReason());
}

StepperStatistics SimbodyStepper::statistics() const {
  StepperStatistics st = m_before;
  if (m_started) {
    st.steps += m_integ->getNumStepsTaken();
    st.evaluations += m_integ->getNumRealizations();
  }
  return st;
}

std::unique_ptr<Stepper> makeStepper(Model& M) {
  const Scenario& sc = M.scenario;
  if (sc.integrator == IntegratorKind::Cvode) return std::make_unique<CvodeStepper>(M, sc.accuracy, sc.max_step);
  return std::make_unique<SimbodyStepper>(M.system, makeIntegrator(sc.integrator, M.system, sc.accuracy, sc.max_step));
}

}  // namespace spine
