#include "algorithms/surfels/surfel_refiner.h"

#include "algorithms/surfels/annealing_refiner.h"
#include "algorithms/surfels/ceres_refiner.h"
#include "algorithms/surfels/surfel_objective.h"

namespace sg {
namespace {

// refinement=none: the initial partition, with its C(S) reported.
class IdentityRefiner : public SurfelRefiner {
 public:
  std::string name() const override { return "none"; }
  Status Refine(const RefinementInput& in, LabelImage* labels,
                RefinementSummary* summary, const RefinementObserver&) override {
    if (!in.frame || !in.normals || !in.features || !in.options) {
      return InvalidArgumentError("refinement: incomplete input");
    }
    *summary = RefinementSummary{};
    summary->refiner = name();
    summary->initial_cost = summary->final_cost =
        EvaluateObjective(*in.frame, *in.normals, *in.features, *labels,
                          in.options->refinement.num_bins);
    summary->termination = "refinement disabled";
    return Status::Ok();
  }
};

}  // namespace

std::unique_ptr<SurfelRefiner> MakeSurfelRefiner(RefinementMethod method) {
  switch (method) {
    case RefinementMethod::kNone: return std::make_unique<IdentityRefiner>();
    case RefinementMethod::kAnnealing: return std::make_unique<AnnealingRefiner>();
    case RefinementMethod::kCeres: return std::make_unique<CeresRefiner>();
  }
  return nullptr;
}

Status CheckRefinementInput(const RefinementInput& in, const LabelImage& labels) {
  if (!in.frame || !in.normals || !in.features || !in.options) {
    return InvalidArgumentError("refinement: incomplete input");
  }
  std::string why;
  if (!in.options->IsValid(&why)) return InvalidArgumentError(why);
  if (labels.width() != in.frame->width || labels.height() != in.frame->height ||
      in.features->valid.size() != in.frame->size() ||
      in.normals->normals.size() != in.frame->size()) {
    return InvalidArgumentError("refinement: labels, normals or features do not "
                                "match frame '" + in.frame->id + "'");
  }
  // A branch-free scan first (vectorised); the loop below names the pixel.
  const Label* lab = labels.data().data();
  const std::uint8_t* valid = in.features->valid.data();
  unsigned bad = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    bad |= static_cast<unsigned>(lab[i] != kUnlabeled) & static_cast<unsigned>(valid[i] == 0);
  }
  for (std::size_t i = 0; bad != 0 && i < labels.size(); ++i) {
    if (labels[i] != kUnlabeled && !in.features->valid[i]) {
      return InvalidArgumentError("refinement: pixel " + std::to_string(i) +
                                  " is labelled but has no valid normal");
    }
  }
  return Status::Ok();
}

double EvaluateObjective(const Frame& frame, const NormalImage& normals,
                         const PointFeatures& features, const LabelImage& labels,
                         int num_bins) {
  return SurfelObjective(frame, normals, features, labels, num_bins).cost();
}

}  // namespace sg
