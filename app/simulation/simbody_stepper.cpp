#include "app/simulation/simbody_stepper.h"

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

}  // namespace spine
