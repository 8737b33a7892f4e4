#include "engine/plant/shank_load_force.h"

namespace rehab {

using namespace SimTK;

ShankLoadForceImpl::ShankLoadForceImpl(const MobilizedBody& shank, double d, LoadProfile profile)
    : shank_(shank), station_in_shank_(0, -d, 0), profile_(std::move(profile)) {}

void ShankLoadForceImpl::calcForce(const State& state, Vector_<SpatialVec>& body_forces, Vector_<Vec3>&,
                                   Vector&) const {
  const double load_N = profile_.magnitude_N(state.getTime());
  if (load_N == 0.0) return;
  shank_.applyForceToBodyPoint(state, station_in_shank_, Vec3(0, -load_N, 0), body_forces);
}

}  // namespace rehab
