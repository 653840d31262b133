#pragma once
// Small helpers the selectors share: K checks, uniform spacing, gaps in frames.
#include <string_view>
#include <vector>

#include "keyframes/selector.hpp"

namespace mocapkf::keyframes {

// The analysed clip's frame count, checked against the curve (same length, at least one frame).
// Throws std::invalid_argument naming `method` otherwise.
int checked_frame_count(const SelectionInput& input, std::string_view method);

// params.k, which `method` requires: std::invalid_argument if unset or below 2.
int required_k(const SelectorParams& params, std::string_view method);

// 0, 1, ..., frames − 1.
std::vector<int> all_frames(int frames);

// round((frames − 1) · i / (k − 1)) for i = 0..k−1: k distinct frames when 2 ≤ k ≤ frames.
std::vector<int> uniform_frames(int frames, int k);

// A duration in seconds as a whole number of frames, at least 1.
int gap_frames(double seconds, double fps);

}  // namespace mocapkf::keyframes
