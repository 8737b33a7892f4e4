#include "engine/reference/fourier_reference.h"

#include <stdexcept>

namespace rehab {

FourierReference::FourierReference(PerJoint<FourierSeries> series) : series_(std::move(series)) {
  if (series_.hip.period_s() != series_.knee.period_s()) {
    throw std::invalid_argument("FourierReference: both joints need the same period");
  }
}

}  // namespace rehab
