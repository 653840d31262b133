#pragma once
// One member of an options struct, as its field table lists it (CurveOptions::fields,
// AnalysisOptions::keyed_fields): `value` is const when the options are.
#include <string_view>

namespace mocapkf::meta {

template <class T>
struct OptionField {
  std::string_view key;  // its name in the params key
  T& value;
  std::string_view help;
};
template <class T>
OptionField(std::string_view, T&, std::string_view) -> OptionField<T>;

}  // namespace mocapkf::meta
