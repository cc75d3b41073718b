#pragma once
/// @file settings_fields.hpp
/// Each settings struct (util/integrator_options.hpp, scene/scene.hpp) lists
/// its fields once, in a `visit_fields(settings, visitor)` beside it that
/// calls visitor(name, field, role) for every field. Whatever enumerates a
/// struct's fields goes through that list: the trajectory fingerprint
/// (scene/scene_fingerprint.hpp) hashes the fields in visit order, by role,
/// and the tests check that the list names as many fields as the struct has
/// (field_count below), so that a new setting cannot be left out.

#include <cstddef>
#include <type_traits>
#include <utility>

namespace myofem {

/// What a field is to the trajectory a scene simulates.
enum class FieldRole {
  /// decides the trajectory: in the fingerprint
  trajectory,
  /// an optional that decides the trajectory when present: in the
  /// fingerprint only then (its value alone, as layout 3 hashed it)
  trajectory_if_present,
  /// decides the trajectory, and came after caches existed: in the
  /// fingerprint after its name, and only where it differs from its type's
  /// zero value (which must be its default), so that the caches written
  /// before it keep matching; a number, flag or choice, or a list (only when
  /// not empty) or an optional (only when present)
  added_later,
  /// follows from other fields that are in the fingerprint (a collider's
  /// shape object from its geometry hash, the measured group from the flags)
  derived,
  /// does not change the trajectory: labels, source lines, the look of the
  /// frames, output spacing
  presentation,
};

/// enable_if for visit_fields(S& settings, ...) taking `Settings` const or not.
template <class S, class Settings>
using if_settings = std::enable_if_t<std::is_same_v<std::remove_const_t<S>, Settings>, int>;

namespace detail {
struct any_field {
  template <class T>
  operator T&() const;  // unevaluated only
};
template <class T, class... Fields>
auto brace_constructible(int) -> decltype(void(T{std::declval<Fields>()...}), std::true_type{});
template <class T, class... Fields>
std::false_type brace_constructible(...);
template <class T, std::size_t... I>
constexpr bool constructible_from(std::index_sequence<I...>) {
  return decltype(brace_constructible<T, decltype((void)I, any_field{})...>(0))::value;
}
}  // namespace detail

/// How many data members the aggregate T has: the most initializers T{...}
/// takes (each converts to any member type; converting to a reference
/// keeps the members' own constructors out of the overload set).
template <class T, std::size_t N = 0>
constexpr std::size_t field_count() {
  static_assert(std::is_aggregate_v<T>, "field_count needs an aggregate");
  if constexpr (detail::constructible_from<T>(std::make_index_sequence<N + 1>{}))
    return field_count<T, N + 1>();
  else
    return N;
}

}  // namespace myofem
