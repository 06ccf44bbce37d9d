#pragma once
// Random kinematic trees for dynamics tests: random branching, joint types and axes, placements
// and physically valid inertias (principal moments of a random box, randomly rotated, so the
// triangle inequality holds as independent engines require).
#include <random>

#include "glissade/model/model.hpp"

namespace glissade::testing {

struct RandomModelOptions {
  int minBodies = 3;        ///< including the base
  int maxBodies = 10;
  int maxFeet = 4;
  double prismaticProbability = 0.2;
};

Model randomModel(std::mt19937& rng, const RandomModelOptions& options = {});

/// A random rotation matrix (uniform).
Mat3 randomRotation(std::mt19937& rng);

/// The spec a Model was built from (its bodies are already in depth-first order), to build a
/// changed copy with Model::build.
ModelSpec specOf(const Model& model);

}  // namespace glissade::testing
