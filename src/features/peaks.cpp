#include "features/peaks.hpp"

#include <algorithm>
#include <iterator>

namespace mocapkf::features {

namespace {

// sign = +1 for maxima of y, −1 for maxima of −y (negation is exact, so both see the same
// comparisons as a negated copy would).
void peaks_into(const Eigen::VectorXd& y, double sign, std::vector<int>& out) {
  const Eigen::Index n = y.size();
  Eigen::Index i = 1;
  while (i < n - 1) {
    if (!(sign * y[i] > sign * y[i - 1])) {
      ++i;
      continue;
    }
    Eigen::Index last = i;  // last sample of a possible flat top starting at i
    while (last + 1 < n && sign * y[last + 1] == sign * y[i]) ++last;
    if (last + 1 < n && sign * y[last + 1] < sign * y[i]) out.push_back(static_cast<int>(i));
    i = last + 1;
  }
}

}  // namespace

std::vector<int> find_peaks(const Eigen::VectorXd& y) {
  std::vector<int> out;
  peaks_into(y, 1.0, out);
  return out;
}

std::vector<int> find_valleys(const Eigen::VectorXd& y) {
  std::vector<int> out;
  peaks_into(y, -1.0, out);
  return out;
}

std::vector<int> extrema_candidates(const Eigen::VectorXd& y) {
  const auto n = static_cast<int>(y.size());
  if (n == 0) return {};
  std::vector<int> maxima, minima;
  peaks_into(y, 1.0, maxima);
  peaks_into(y, -1.0, minima);
  std::vector<int> out;
  out.reserve(maxima.size() + minima.size() + 2);
  out.push_back(0);
  std::merge(maxima.begin(), maxima.end(), minima.begin(), minima.end(), std::back_inserter(out));
  out.push_back(n - 1);
  out.erase(std::unique(out.begin(), out.end()), out.end());  // a max and a min never share a frame
  return out;
}

}  // namespace mocapkf::features
