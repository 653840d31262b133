#pragma once
// The paper's split-and-merge by curve amplitude (docs/method.md, steps 5, 6 and "Exactly K"),
// as plain functions so each step can be tested on a hand-made curve. Amplitude::select
// (amplitude.cpp) chains them.
#include <vector>

#include <Eigen/Core>

#include "keyframes/method.hpp"

namespace mocapkf::keyframes {

// The paper's method: extrema of the feature curve, split where it swings far, merged where
// frames crowd. Its K is the default K of the methods that need one.
struct Amplitude {
  static constexpr MethodInfo info{"amplitude", "the paper's: extrema of the feature curve, split by amplitude, merged",
                                   KUse::Optional, Role::Paper};
  struct Settings {
    double tau = 0.5;         // curve std devs: an amplitude <= tau between neighbours inserts nothing
    double s = 1.0;           // curve std devs: one inserted frame per s of amplitude above that
    double min_gap_s = 0.05;  // seconds: frames closer than this collapse
    template <class S, class F>
    static constexpr void fields(S& x, F&& f) {
      f(Field{"tau", x.tau, "tau", "no split below this amplitude (curve std devs)"});
      f(Field{"s", x.s, "s", "one inserted frame per this much amplitude (curve std devs)"});
      f(Field{"min_gap_s", x.min_gap_s, "min-gap", "merge key frames closer than this (seconds)"});
    }
    void validate() const;
  };
  static std::vector<int> select(const SelectionInput& input, const Request& request, const Settings& settings);
};

}  // namespace mocapkf::keyframes

namespace mocapkf::keyframes::amplitude {

// Sample standard deviation (n − 1) of the curve, as MATLAB's std; 0 for fewer than 2 samples.
double curve_sigma(const Eigen::VectorXd& curve);

// Frames inserted between candidates `gap` frames apart whose curve values differ by
// `amplitude`: 0 if amplitude ≤ tau·sigma, else floor(amplitude / (s·sigma)), never more than
// the gap − 1 frames strictly between them.
int split_count(double amplitude, double sigma, double tau, double s, int gap);

// Step 5: the candidates (sorted, unique) plus, between each adjacent pair a < b, split_count
// frames at a + round((b − a)·i / (n + 1)), i = 1..n. Sorted and unique; written into `out`.
void split(const Eigen::VectorXd& curve, const std::vector<int>& candidates, double sigma, double tau, double s,
           std::vector<int>& out);

// Step 6: walk the sorted frames, drop one closer than `min_gap` to the previously kept frame.
// The first frame stays, and so does the last: if it is too close to the previously kept frame,
// that frame goes instead (unless it is the first).
void merge(const std::vector<int>& sorted, int min_gap, std::vector<int>& out);

// Step 7: exactly `k` frames (2 ≤ k < frames): bisection on s for the count closest to k,
// then the midpoints of the highest-amplitude segments are added, or the closest pairs thinned
// (the member of the pair the curve predicts best from its neighbours goes), until there are k.
std::vector<int> exactly_k(const Eigen::VectorXd& curve, const std::vector<int>& candidates, double sigma, double tau,
                           int min_gap, int k);

}  // namespace mocapkf::keyframes::amplitude
