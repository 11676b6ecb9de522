#include "algorithms/surfels/ceres_refiner.h"

#include <chrono>
#include <cmath>

#include "algorithms/surfels/ceres_refinement.h"

// The round loop of CeresRefiner and its report (RefinementSummary); the
// fits are in ceres_refinement_fits.cc, the reassignment in
// ceres_reassignment.cc.
namespace sg {
namespace {

double Ms(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

Status CeresRefiner::Refine(const RefinementInput& in, LabelImage* labels,
                            RefinementSummary* summary, const RefinementObserver& observer) {
  SG_RETURN_IF_ERROR(CheckRefinementInput(in, *labels));
  const CeresRefinementOptions& opt = in.options->refinement.ceres;
  *summary = RefinementSummary{};
  summary->refiner = name();
  ceres_refinement::Refinement r(in, labels, summary);
  r.UpdateMeans();
  r.FitDirty(0);
  double cost = r.TotalCost();
  summary->initial_cost = cost;
  summary->termination = opt.max_rounds == 0 ? "max_rounds is 0" : "reached max_rounds";
  for (int t = 1; t <= opt.max_rounds; ++t) {
    const auto start = std::chrono::steady_clock::now();
    RefinementIteration it;
    it.iteration = t;
    std::size_t boundary = 0;
    it.moved_points = r.Reassign(&it.boundary_points, &boundary);
    r.UpdateMeans();
    r.FitDirty(t);
    it.cost = r.TotalCost();
    it.delta = it.cost - cost;
    it.accepted = it.moved_points > 0;
    it.labels = labels;
    it.ms = Ms(start);
    summary->iterations = t;
    summary->accepted += it.accepted ? 1 : 0;
    summary->cost_history.push_back(it.cost);
    summary->iteration_ms.push_back(it.ms);
    const bool keep_going = !observer || observer(it);
    const double previous = cost;
    cost = it.cost;
    const char* stop = nullptr;
    if (it.moved_points == 0) stop = "no boundary point changes its surfel";
    else if (static_cast<double>(it.moved_points) <
             opt.min_moved_fraction * static_cast<double>(boundary)) {
      stop = "fewer than min_moved_fraction of the boundary points moved";
    } else if (std::fabs(it.delta) < opt.epsilon * std::fabs(previous)) stop = "|dE| below epsilon * E";
    else if (!keep_going) stop = "stopped by the observer";
    if (stop) {
      summary->termination = stop;
      break;
    }
  }
  summary->final_cost = cost;
  models_ = r.Models();
  return Status::Ok();
}

}  // namespace sg
