#include "synth/airframe/airframe_derived.h"

#include "synth/airframe/airframe_checks.h"
#include "synth/airframe/control_allocation.h"
#include "synth/airframe/lae_to_lve.h"
#include "synth/airframe/pseudo_inverse.h"

namespace ftc::airframe {

Eigen::Matrix4d NominalMapping(const Airframe& airframe) {
  Eigen::Matrix4d u = Eigen::Matrix4d::Zero();
  u(0, 0) = airframe.mass;
  u.bottomRightCorner<3, 3>() = airframe.inertia;
  return u;
}

AirframeDerived DeriveAirframe(const Airframe& airframe) {
  RequireValidAirframe(airframe);
  AirframeDerived d;
  d.bca = ControlAllocationMatrix(airframe);
  d.bca_pinv = PseudoInverse(d.bca);
  d.lae_to_lve = LaeToLveMatrix(d.bca);
  d.upsilon0 = NominalMapping(airframe);
  return d;
}

}  // namespace ftc::airframe
