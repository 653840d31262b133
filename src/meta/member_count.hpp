#pragma once
// Compile-time member counting for the field tables (a method's Settings::fields, Metrics::fields,
// CurveOptions::fields): a table that misses a member of its struct does not compile.
#include <cstddef>
#include <utility>

namespace mocapkf::meta {

namespace detail {

// Converts to anything: counts an aggregate's members (T{any, any, ...} compiles for at most
// as many initialisers as T has members; no member here is itself an aggregate).
struct AnyValue {
  template <class T>
  operator T() const;
};

template <class T, std::size_t... I>
constexpr bool brace_initialisable(std::index_sequence<I...>) {
  return requires { T{(static_cast<void>(I), AnyValue{})...}; };
}

}  // namespace detail

// The number of members of aggregate T.
template <class T, std::size_t N = 0>
constexpr std::size_t member_count() {
  if constexpr (detail::brace_initialisable<T>(std::make_index_sequence<N + 1>{}))
    return member_count<T, N + 1>();
  else
    return N;
}

// The number of fields T::fields lists for a default T.
template <class T>
constexpr std::size_t listed_field_count() {
  T value{};
  std::size_t n = 0;
  T::fields(value, [&n](auto) { ++n; });
  return n;
}

// True when T::fields lists every member of T.
template <class T>
constexpr bool lists_every_member() {
  return listed_field_count<T>() == member_count<T>();
}

}  // namespace mocapkf::meta
