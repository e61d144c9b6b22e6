#pragma once

/// Umbrella header: everything a user of the library needs.

#include "hybridcat/core/error.h"
#include "hybridcat/core/result.h"
#include "hybridcat/core/rng.h"
#include "hybridcat/knowledge/action_set.h"
#include "hybridcat/knowledge/category.h"
#include "hybridcat/knowledge/decision.h"
#include "hybridcat/knowledge/experience.h"
#include "hybridcat/knowledge/interval.h"
#include "hybridcat/knowledge/learner.h"
#include "hybridcat/knowledge/learner_options.h"
#include "hybridcat/knowledge/learner_state.h"
#include "hybridcat/knowledge/schema.h"
#include "hybridcat/knowledge/similarity.h"
#include "hybridcat/knowledge/weights.h"
#include "hybridcat/learning/mlp_classifier.h"
#include "hybridcat/render/scene.h"
#include "hybridcat/version.h"
#include "hybridcat/vision/debug_figures.h"
#include "hybridcat/vision/image_input.h"
#include "hybridcat/vision/perception.h"
