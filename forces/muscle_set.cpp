#include "forces/muscle_set.h"

#include <cmath>
#include <stdexcept>

namespace spine {

using SimTK::Vec3;

struct MuscleSet::Evaluation {
  std::shared_ptr<const PathGeometry> geometry;   // of this state's (t, q, u)
  std::vector<double> gamma, q, l_ce, v_ce, l_mtc, v_mtc, stim;
  std::vector<law::MuscleDynamics> dyn;
};

MuscleSet::MuscleSet(const SimTK::GeneralForceSubsystem& forces, const SimTK::SimbodyMatterSubsystem& matter,
                     std::vector<MuscleElement> muscles)
    : m_forces(forces), m_matter(matter), m_muscles(std::move(muscles)) {
  for (MuscleElement& m : m_muscles) {
    if (m.path.size() < 2) throw std::invalid_argument("muscle '" + m.name + "' needs at least two path points");
    try {
      m.constants = law::makeMuscleConstants(m.params);
    } catch (const std::exception& e) {
      throw std::invalid_argument("muscle '" + m.name + "': " + e.what());
    }
  }
  // Where each muscle's unit path forces start (one per path point).
  m_unitStart.assign(m_muscles.size() + 1, 0);
  for (size_t i = 0; i < m_muscles.size(); ++i) m_unitStart[i + 1] = m_unitStart[i] + m_muscles[i].path.size();
}

int MuscleSet::indexOf(const std::string& name) const {
  for (int i = 0; i < size(); ++i)
    if (m_muscles[i].name == name) return i;
  return -1;
}

void MuscleSet::realizeTopology(SimTK::State& s) const {
  SimTK::Vector z0(2 * size());
  for (int i = 0; i < size(); ++i) {
    z0[2 * i] = 0;          // γ (or q); set properly by initializeStates
    z0[2 * i + 1] = 1.0;    // l_CE / l_CE,opt
  }
  m_z0 = m_forces.allocateZ(s, z0);
  m_cache = m_forces.allocateLazyCacheEntry(s, SimTK::Stage::Dynamics, new SimTK::Value<Evaluation>());
}

MuscleSet::Path MuscleSet::path(const BodyKinematics& bk, int i) const {
  const std::vector<LineStation>& pts = m_muscles[i].path;
  Path p;
  Vec3 xPrev, vPrev;
  bk.station(pts[0].body, pts[0].station, xPrev, vPrev);
  for (size_t k = 1; k < pts.size(); ++k) {
    Vec3 x, v;
    bk.station(pts[k].body, pts[k].station, x, v);
    const Vec3 d = x - xPrev;
    const double len = d.norm();
    const Vec3 e = len > 0 ? d / len : Vec3(0);
    if (k == 1) p.e_first = e;
    p.length += len;
    p.speed += ~e * (v - vPrev);
    xPrev = x;
    vPrev = v;
  }
  return p;
}

double MuscleSet::activity(int i, double gamma, double l_ce) const {
  const MuscleElement& m = m_muscles[i];
  if (m.activation.kind == ActivationModel::Kind::FirstOrder) return gamma;
  return law::hatzeActivation(m.activation.hatze, gamma, l_ce, m.params.l_CE_opt);
}

const MuscleSet::Evaluation& MuscleSet::evaluate(const SimTK::State& s) const {
  if (m_forces.isCacheValueRealized(s, m_cache))
    return SimTK::Value<Evaluation>::downcast(m_forces.getCacheEntry(s, m_cache));
  Evaluation& ev = SimTK::Value<Evaluation>::updDowncast(m_forces.updCacheEntry(s, m_cache));
  const int n = size();
  if (!m_memoGeometry || !m_kinematicsMemo.matches(s)) {
    m_memoGeometry = makeGeometry(s);
    m_kinematicsMemo.store(s);
  }
  ev.geometry = m_memoGeometry;
  m_lawMemo.resize(n);
  ev.gamma.resize(n);
  ev.q.resize(n);
  ev.l_ce.resize(n);
  ev.v_ce.resize(n);
  ev.l_mtc.resize(n);
  ev.v_mtc.resize(n);
  ev.stim.assign(n, 0.0);
  ev.dyn.resize(n);
  const SimTK::Vector& z = m_forces.getZ(s);
  for (int i = 0; i < n; ++i) {
    const MuscleElement& m = m_muscles[i];
    ev.gamma[i] = z[m_z0 + 2 * i];
    ev.l_ce[i] = z[m_z0 + 2 * i + 1] * m.params.l_CE_opt;
    LawMemo& lm = m_lawMemo[i];
    const Path& p = ev.geometry->paths[i];
    if (lm.l_mtc != p.length || lm.v_mtc != p.speed || lm.gamma != ev.gamma[i] || lm.l_ce != ev.l_ce[i]) {
      lm.q = activity(i, ev.gamma[i], ev.l_ce[i]);
      lm.dyn = law::calcMuscle(m.constants, ev.l_ce[i], p.length, p.speed, lm.q);
      lm.l_mtc = p.length;
      lm.v_mtc = p.speed;
      lm.gamma = ev.gamma[i];
      lm.l_ce = ev.l_ce[i];
    }
    ev.q[i] = lm.q;
    ev.dyn[i] = lm.dyn;
    ev.v_ce[i] = ev.dyn[i].dl_CE;
    ev.l_mtc[i] = p.length;
    ev.v_mtc[i] = p.speed;
  }
  if (m_stim) m_stim->calcStimulation(s, MuscleSignals{ev.l_ce, ev.v_ce, ev.l_mtc, ev.v_mtc}, ev.stim);
  m_forces.markCacheValueRealized(s, m_cache);
  return ev;
}

std::shared_ptr<const MuscleSet::PathGeometry> MuscleSet::makeGeometry(const SimTK::State& s) const {
  BodyKinematics bk;
  bk.update(m_matter, s);
  auto g = std::make_shared<PathGeometry>();
  g->paths.resize(size_t(size()));
  g->unitForces.reserve(m_unitStart.back());
  for (int i = 0; i < size(); ++i) {
    g->paths[size_t(i)] = path(bk, i);
    // Each segment pulls its two end points towards each other: point k feels e_k - e_{k-1} per
    // newton, with e_k the unit vector from point k to point k+1.
    const std::vector<LineStation>& pts = m_muscles[i].path;
    for (size_t k = 0; k < pts.size(); ++k) {
      Vec3 f(0);
      if (k + 1 < pts.size()) f += calcLineKinematics(bk, pts[k], pts[k + 1]).e_G;
      if (k > 0) f -= calcLineKinematics(bk, pts[k - 1], pts[k]).e_G;
      const Vec3 r_G = bk.X_GB(pts[k].body).R() * pts[k].station;
      g->unitForces.emplace_back(pts[k].body, SimTK::SpatialVec(r_G % f, f));
    }
  }
  return g;
}

void MuscleSet::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                          SimTK::Vector_<Vec3>&, SimTK::Vector&) const {
  const Evaluation& ev = evaluate(s);
  for (int i = 0; i < size(); ++i) {
    const double F = ev.dyn[i].F_MTC;
    if (F <= 0) continue;
    for (size_t k = m_unitStart[size_t(i)]; k < m_unitStart[size_t(i) + 1]; ++k)
      bodyForces[ev.geometry->unitForces[k].first] += F * ev.geometry->unitForces[k].second;
  }
}

void MuscleSet::realizeAcceleration(const SimTK::State& s) const {
  const Evaluation& ev = evaluate(s);
  SimTK::Vector& zdot = m_forces.updZDot(s);
  for (int i = 0; i < size(); ++i) {
    const MuscleElement& m = m_muscles[i];
    const double stim = ev.stim[i];
    zdot[m_z0 + 2 * i] = m.activation.kind == ActivationModel::Kind::FirstOrder
                             ? law::firstOrderActivationRate(m.activation.first_order, stim, ev.gamma[i])
                             : law::hatzeGammaRate(m.activation.hatze, stim, ev.gamma[i]);
    zdot[m_z0 + 2 * i + 1] = ev.v_ce[i] / m.params.l_CE_opt;
  }
}

void MuscleSet::initializeStates(SimTK::State& s, const std::vector<double>& stim0) const {
  BodyKinematics bk;
  bk.update(m_matter, s);
  SimTK::Vector& z = m_forces.updZ(s);
  for (int i = 0; i < size(); ++i) {
    const MuscleElement& m = m_muscles[i];
    const double l_mtc = path(bk, i).length;
    double gamma0 = stim0[i];   // steady state of dγ/dt = m (STIM - γ) (and of first-order q)
    if (m.activation.kind == ActivationModel::Kind::FirstOrder)
      gamma0 = law::firstOrderSteadyStateActivation(m.activation.first_order, stim0[i]);
    const auto qOf = [&](double l_ce) { return activity(i, gamma0, l_ce); };
    const double l_ce = law::solveInitialCELength(m.constants, l_mtc, qOf);
    z[m_z0 + 2 * i] = gamma0;
    z[m_z0 + 2 * i + 1] = l_ce / m.params.l_CE_opt;
  }
}

void MuscleSet::initializeStatesAtOptimalLength(SimTK::State& s, const std::vector<double>& stim0) const {
  SimTK::Vector& z = m_forces.updZ(s);
  for (int i = 0; i < size(); ++i) {
    const MuscleElement& m = m_muscles[i];
    z[m_z0 + 2 * i] = m.activation.kind == ActivationModel::Kind::FirstOrder
                          ? law::firstOrderSteadyStateActivation(m.activation.first_order, stim0[i])
                          : stim0[i];
    z[m_z0 + 2 * i + 1] = 1.0;
  }
}

MuscleSignalValues MuscleSet::signals(const SimTK::State& s) const {
  const Evaluation& ev = evaluate(s);
  return MuscleSignalValues{ev.l_ce, ev.v_ce, ev.l_mtc, ev.v_mtc};
}

MuscleReading MuscleSet::read(const SimTK::State& s, int i) const {
  const Evaluation& ev = evaluate(s);
  MuscleReading r;
  r.l_mtc = ev.geometry->paths[i].length;
  r.v_mtc = ev.geometry->paths[i].speed;
  r.l_ce = ev.l_ce[i];
  r.v_ce = ev.v_ce[i];
  r.gamma = ev.gamma[i];
  r.q = ev.q[i];
  r.stim = ev.stim[i];
  const law::MuscleDynamics& d = ev.dyn[i];
  r.F_mtc = d.F_MTC;
  r.F_ce = d.F_CE;
  r.F_pee = d.F_PEE;
  r.F_see = d.F_SEE;
  r.F_sde = d.F_SDE;
  r.Fnorm = d.F_MTC / m_muscles[i].params.F_max;
  r.e_first_G = ev.geometry->paths[i].e_first;
  return r;
}

}  // namespace spine
