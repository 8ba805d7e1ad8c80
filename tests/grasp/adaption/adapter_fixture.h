#pragma once
// What the adapter's tests share: the paper's action set and a tactile predictor trained on the
// blob world's transitions (synthetic_world.h).

#include "grasp/adaption/action_set.h"
#include "grasp/adaption/tactile_predictor.h"
#include "synthetic_world.h"

namespace grasp::testing {

/// The paper's four actions (ActionSet's defaults).
inline const ActionSet& PaperActions() {
  static const ActionSet actions;
  return actions;
}

/// A predictor trained on 150 blob-world transitions (seed 7) of PaperActions().
inline const TactilePredictor& BlobAdapterPredictor() {
  static const TactilePredictor predictor =
      TactilePredictor::Train(WorldLayout(), BlobTransitions(PaperActions(), 150, 7));
  return predictor;
}

}  // namespace grasp::testing
