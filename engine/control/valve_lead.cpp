#include "engine/control/valve_lead.h"

namespace rehab {

double valveLead_rad_s2(const DesignDrift& drift, const PerJoint<ReferencePoint>& reference_now,
                        const PerJoint<ReferencePoint>& reference_ahead) {
  return drift(reference_ahead) - drift(reference_now);
}

}  // namespace rehab
