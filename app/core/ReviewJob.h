#pragma once
// `plumb review` as a function: a recorded session registered with the engine, then its capture
// compared with the model element by element (see desktop/deviation/ElementReview.h).

#include <QJsonObject>
#include <QString>
#include <string>
#include <vector>

#include "core/RegisterJob.h"
#include "desktop/deviation/ElementReview.h"
#include "desktop/model/Model.h"

namespace plumb {

struct ReviewRequest {
  QString modelPath;
  RegisterRequest registration;  ///< Pack, session, engine options.
  ReviewOptions review;
};

struct ReviewOutcome {
  Model model;
  RegisterOutcome registration;
  std::vector<ElementReview> elements;        ///< Indexed like model.elements.
  std::vector<UnexpectedCluster> unexpected;  ///< Mesh frame (add model.origin for BIM).
  QJsonObject summary;                        ///< What `plumb review --json` prints.
};

/// Throws Error when the session does not register (deviations need a confident pose).
ReviewOutcome runReview(const ReviewRequest& request, const Progress& progress);

/// One row per observed element: GlobalId, type, name, storey, every figure with its unit in
/// the header, status.
std::string elementReviewCsv(const Model& model, const std::vector<ElementReview>& elements);

}  // namespace plumb
