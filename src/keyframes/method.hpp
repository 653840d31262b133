#pragma once
// What a key-frame method is made of. Each method is one struct in its own header:
//
//   struct Chord {
//     static constexpr MethodInfo info{"chord", "uniform keys moved to ...", KUse::Required};
//     struct Settings {                       // its parameters, with their defaults
//       int max_sweeps = 50;
//       template <class S, class F> static constexpr void fields(S& s, F&& f) {  // every member
//         f(Field{"max_sweeps", s.max_sweeps, "", "sweeps of local moves at most"});
//       }
//       void validate() const;                // std::invalid_argument naming the value
//     };
//     static std::vector<int> select(const SelectionInput&, const Request&, const Settings&);
//   };
//
// and one row in keyframes/methods.hpp. Everything else (the command-line options and choices,
// the params key, the stored parameter JSON, the docs check) is derived from those.
#include <concepts>
#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "eval/reconstruct.hpp"
#include "eval/segment_errors.hpp"
#include "features/curve.hpp"
#include "meta/member_count.hpp"
#include "motion/clip.hpp"
#include "motion/fk.hpp"

namespace mocapkf::keyframes {

struct SelectionInput {
  const motion::Clip& clip;                // the analysed frames (inserted T-pose left out)
  const motion::ClipPositions& positions;  // forward kinematics of `clip`
  const features::FeatureCurve& curve;     // compute_curve of `clip`
  double height = 0.0;                     // skeleton height, file units
  // `clip`'s KeyValues, made once per clip, for methods that rebuild it; a method makes its own
  // when these are missing or for another interpolation.
  const eval::KeyValues* key_values = nullptr;
  // Where a method that verifies rebuilt segments (budget) leaves their per-frame errors, for
  // measure() to reuse; the one member a method writes to. Optional.
  eval::SegmentErrors* segment_errors = nullptr;
};

// What every method is given besides its own settings. Checked before a method sees it: k is
// set and ≥ 2 when the method requires K, and below the frame count (K ≥ T gives every frame
// without asking the method).
struct Request {
  std::optional<int> k;  // exactly this many key frames
  eval::Interpolation interpolation = eval::Interpolation::Linear;
};

// How a method uses K.
enum class KUse {
  None,      // chooses its own count and ignores K (budget)
  Optional,  // chooses its own count unless given K (amplitude)
  Required,  // needs K; when none is given, the analysis passes the default-K method's count
};

// What a method is there for, in every table that compares methods.
enum class Role {
  Paper,     // the paper's method, kept for reproduction
  Baseline,  // what the paper compares against
  Ours,      // ours: the ones to use
  Bound,     // exact but slow: a bound to measure the others against, not a contender
};
std::string_view to_string(Role role);  // "paper", "baseline", "ours", "bound"

struct MethodInfo {
  std::string_view id;       // the name on the command line and in the index
  std::string_view summary;  // one line for --help and the docs
  KUse k = KUse::Required;
  Role role = Role::Ours;
  // Raised whenever the method picks other keys for the same settings. It is part of the params
  // key (from 2 on), so an index run by an older build re-analyses the clips this method's
  // change touches, and keeps the rest.
  int revision = 1;
  // The rebuild the method selects and is measured under unless --interp names one for every
  // method: budget's answer is the one an animation package plays back (cubic curves), the
  // paper's comparison stays linear.
  eval::Interpolation interpolation = eval::Interpolation::Linear;
};

// One member of a method's Settings, as its `fields` function lists it. `value` is const when
// the Settings are.
template <class T>
struct Field {
  std::string_view key;  // JSON key: stored parameters and the params key
  T& value;
  std::string_view flag;  // command-line option without "--"; empty: not on the command line.
                          // Methods may share a flag (both then take its value).
  std::string_view help;
};
template <class T>
Field(std::string_view, T&, std::string_view, std::string_view) -> Field<T>;

template <class M>
concept Method = requires(const SelectionInput& in, const Request& r, typename M::Settings& s,
                          const typename M::Settings& cs) {
  { M::info } -> std::convertible_to<MethodInfo>;
  { M::select(in, r, cs) } -> std::same_as<std::vector<int>>;
  cs.validate();
  M::Settings::fields(s, [](auto) {});
  M::Settings::fields(cs, [](auto) {});
};

// True when S::fields lists every member of S: a member added without its line there does
// not compile (methods.hpp asserts this for every method).
template <class S>
constexpr bool lists_every_member() {
  return meta::lists_every_member<S>();
}

}  // namespace mocapkf::keyframes
