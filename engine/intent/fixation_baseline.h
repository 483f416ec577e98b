#pragma once

// The winning-AOI fixation baseline (Fuchs & Belardinelli 2021; paper §VII-C):
// no HMM, only "which object did the gaze win most in the window".
//
// At frame t, over the window of the last `window_frames` frames (frames
// before the trial start are absent): the grasp state at t chooses the
// phase (GS = 0 → pick candidates, GS = 1 → place candidates); each window
// frame votes for the candidate of that phase with the largest AOI value
// (frames where every such AOI is 0 do not vote); the candidate with the most
// votes is predicted if it holds a strict majority of the window's frames,
// otherwise there is no prediction. Ties go to the lower candidate index.

#include <vector>

#include <Eigen/Core>

#include "engine/intent/candidates.h"

namespace intentscope::intent {

/// `features`: frames × columns raw feature table of one trial and hand (the
/// columns `layout` was built for). Returns, per frame, the predicted
/// candidate index (into layout.candidates()) or −1.
std::vector<int> FixationBaseline(const CandidateLayout& layout, const Eigen::Ref<const Eigen::MatrixXd>& features,
                                  int window_frames);

}  // namespace intentscope::intent
