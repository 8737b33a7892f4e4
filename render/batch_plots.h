#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "render/batch_summary.h"
#include "render/run_plots.h"

namespace rehab::render {

// "metrics_by_condition": grouped bars, conditions along x (in order of
// first appearance), one bar per controller; rows RMSE [deg], max |e| [deg]
// and chattering [kPa/s], columns hip and knee. Where several runs share a
// condition and controller (repeats, Monte-Carlo), the bar is their mean and
// a whisker spans their minimum to maximum.
// With more than kMaxBarConditions conditions bars are unreadable (a
// 300-run sweep would draw 300 groups): no figure then, and
// batchPlotsNote() says why. Plots for large batches are to come.
inline constexpr std::size_t kMaxBarConditions = 12;
std::vector<NamedFigure> batchFigures(const std::vector<BatchRunSummary>& runs);

// Why batchFigures() draws nothing for these runs, for the report; empty
// when it draws its figure (or when there is no run).
std::string batchPlotsNote(const std::vector<BatchRunSummary>& runs);

}  // namespace rehab::render
