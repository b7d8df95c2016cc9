// Static equilibrium of the spinal joints: Newton iterations on the free spinal coordinates q so
// that the generalised forces of the discs, ligaments and muscles (and gravity, if asked) vanish
// at zero velocity. Used for the initial state of a scenario (<initial spine_equilibrium>):
// a body in free fall carries no gravity load internally ("internal"), so the heel impact
// starts from the posture in which disc forces balance the ligament pre-tension.
#pragma once

#include <functional>

#include "Simbody.h"
#include "app/model/model.h"

namespace spine {

struct EquilibriumResult {
  int iterations = 0;
  double residual = 0;     // largest remaining generalised force (N or N m)
  bool converged = false;
};

// Changes the spinal q's of `s` in place. With `withGravity` false the gravity element is
// disabled while solving (and enabled again afterwards).
// `prepare` is called on the state before every evaluation of the forces: the muscle states are
// re-solved there for the trial posture (isometric force equilibrium at that posture), so that
// posture and muscle states come out consistent and the start is static.
EquilibriumResult equilibrateSpine(const Model& model, SimTK::State& s, bool withGravity, double tolerance = 1e-6,
                                   int maxIterations = 50,
                                   const std::function<void(SimTK::State&)>& prepare = nullptr);

// Largest generalised force (N or N m) on the free spinal coordinates at zero velocity: how far a
// state is from static equilibrium of the spine (gravity included if enabled). Changes nothing
// in `s` but its cache.
double spinalResidual(const Model& model, const SimTK::State& s);

}  // namespace spine
