#include "State.hpp"

namespace ancf {

State initialState(const Model& m) {
  State s;
  s.t = 0;
  s.e = m.initialPositions;
  s.v = m.initialVelocities;
  s.a = VecX::Zero(m.dofCount());
  m.applyPrescribed(0.0, s.e, &s.v, &s.a);
  return s;
}

}  // namespace ancf
