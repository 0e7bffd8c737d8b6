#pragma once
// How a measurement reports its progress: the phase's name and (done, total).
#include <functional>
#include <string_view>

namespace dpcheck::analysis {

using StepProgress = std::function<void(std::string_view step, int done, int total)>;

}  // namespace dpcheck::analysis
