#pragma once
// Runs one trial of a study in this process and returns its record. Meant to run in a child
// process of `tie study` (each trial starts from a fresh process: OMPL's global random seed is set
// per trial, and a crash costs one trial only).
#include "tie/study/study_config.hpp"
#include "tie/study/trial_record.hpp"

namespace tie::study {

TrialRecord runTrial(const TrialSpec& spec, const TrialSettings& settings);

}  // namespace tie::study
