#pragma once
#include <vector>

#include "render/batch_summary.h"
#include "render/run_plots.h"

namespace rehab::render {

// "metrics_by_condition": grouped bars, conditions along x (in order of
// first appearance), one bar per controller; rows RMSE [deg], max |e| [deg]
// and chattering [kPa/s], columns hip and knee. Where several runs share a
// condition and controller (repeats, Monte-Carlo), the bar is their mean and
// a whisker spans their minimum to maximum.
std::vector<NamedFigure> batchFigures(const std::vector<BatchRunSummary>& runs);

}  // namespace rehab::render
