// Private: the synthetic scenes draw from the project's one source of randomness.
#pragma once

#include "mdock/util/random.hpp"

namespace mdock::synth::detail {
using util::MixSeed;
using util::Random;
}  // namespace mdock::synth::detail
