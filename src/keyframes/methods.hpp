#pragma once
// The one table of key-frame methods. Adding a method: its header and source (see
// keyframes/method.hpp for the shape) plus one entry in `Methods` below. Everything else —
// command-line choices and options, validation, the stored parameter JSON, the params key, the
// docs check — is derived from this table.
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include "keyframes/amplitude.hpp"
#include "keyframes/budget.hpp"
#include "keyframes/chord.hpp"
#include "keyframes/exact.hpp"
#include "keyframes/method.hpp"
#include "keyframes/nearopt.hpp"
#include "keyframes/optimal.hpp"
#include "keyframes/quaternion.hpp"
#include "keyframes/saliency.hpp"
#include "keyframes/uniform.hpp"

namespace mocapkf::keyframes {

template <Method... M>
struct MethodTable {
  static_assert((lists_every_member<typename M::Settings>() && ...),
                "a method's Settings::fields must list every member of its Settings");
  using Settings = std::tuple<typename M::Settings...>;
  // Calls f(std::type_identity<M>{}) for each method, in table order.
  template <class F>
  static void for_each(F&& f) {
    (f(std::type_identity<M>{}), ...);
  }
};

// In this order on the command line, in --help, in the docs and in every table of results:
// budget (the fewest keys that look right) next to the paper's amplitude, whose own K can be far
// too small for long clips.
using Methods = MethodTable<Amplitude, Budget, Uniform, Saliency, Quaternion, Chord, Nearopt, Optimal, BudgetExact>;

// Methods that need K and are given none take this method's count (the paper's Table 3 compares
// every method at the compression the amplitude method chose).
using DefaultKMethod = Amplitude;

// Everything a selection depends on: K, the interpolation, and every method's own settings.
struct Params {
  std::optional<int> k;  // exactly this many key frames; unset: methods needing K get the default K
  // Every method's rebuild when set (--interp); unset: each method's own (MethodInfo::interpolation).
  std::optional<eval::Interpolation> interpolation;
  Methods::Settings settings;

  template <class M>
  typename M::Settings& of() {
    return std::get<typename M::Settings>(settings);
  }
  template <class M>
  const typename M::Settings& of() const {
    return std::get<typename M::Settings>(settings);
  }
};

// The rows of the table, in order.
const std::vector<MethodInfo>& method_infos();
// "amplitude, uniform, ...".
std::string method_list();
// The method called `id`; std::invalid_argument naming the known methods otherwise.
const MethodInfo& find_method(std::string_view id);

// The method called `id`, or nullptr (e.g. a method stored by another version of mocapkf).
const MethodInfo* lookup_method(std::string_view id);
// Where method `id` stands in the table (0 first); methods not in it come after every row.
std::size_t method_rank(std::string_view id);
// "paper", "baseline", "ours" or "bound" for method `id`; "unknown" for a method not in the table.
std::string_view role_label(std::string_view id);
// The interpolation method `id` selects and is measured under: params.interpolation when set,
// else the method's own. std::invalid_argument for an unknown method.
eval::Interpolation interpolation_for(std::string_view id, const Params& params);
// Checks every method's settings (validate()), whether or not it runs: std::invalid_argument.
void validate_settings(const Params& params);
// Checks that method `id` can run with `params`: known, its settings valid, and every optional
// setting it has given (e.g. budget's tolerance). std::invalid_argument naming what is missing.
void check_runnable(std::string_view id, const Params& params);

// Method `id`'s key frames: sorted, unique indices in [0, T) with 0 and T − 1. The checks every
// method shares come first (check_runnable; at least one frame; positions for every frame; K set
// and ≥ 2 when required; K ≥ T gives every frame), then the method's own. Throws
// std::invalid_argument for unusable parameters or input.
std::vector<int> select(std::string_view id, const SelectionInput& input, const Params& params);

// What determined method `id`'s result, as stored in the index: "k" (methods that use K) and
// each of its settings under its key.
nlohmann::json parameters_json(std::string_view id, const Params& params);

// Calls f(info, field) for every field of every method's settings, in table order.
template <class P, class F>
requires std::is_same_v<std::remove_const_t<P>, Params>
void for_each_field(P& params, F&& f) {
  Methods::for_each([&]<class M>(std::type_identity<M>) {
    auto& settings = std::get<typename M::Settings>(params.settings);
    M::Settings::fields(settings, [&](auto field) { f(M::info, field); });
  });
}

}  // namespace mocapkf::keyframes
