#pragma once
// Compile-time lists of types, and the run-time choice of one of them. The collision rules
// (md/rules/rule_list.hpp) and the thermostats (md/thermostats/thermostat_list.hpp) are such lists:
// one list drives the configuration's names, the dispatch from a configuration to the solver's
// types (md/run/engine_types.hpp) and the explicit instances (md/edmd/instances.hpp).

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>

namespace haff::md {

template <class... Ts>
struct TypeList {
  static constexpr std::size_t size = sizeof...(Ts);
  // Every member's `name`, in list order.
  static constexpr std::array<const char*, sizeof...(Ts)> names{Ts::name...};
};

// TypeList<void, Ts...> -> TypeList<Ts...>: lets an X-macro list of `, T` items form a TypeList.
template <class List>
struct DropLeadingVoid;
template <class... Ts>
struct DropLeadingVoid<TypeList<void, Ts...>> {
  using type = TypeList<Ts...>;
};

// The position of T in List (a compile error when T is not in it).
template <class T, class List>
struct IndexOf;
template <class T, class... Ts>
struct IndexOf<T, TypeList<T, Ts...>> : std::integral_constant<std::size_t, 0> {};
template <class T, class U, class... Ts>
struct IndexOf<T, TypeList<U, Ts...>> : std::integral_constant<std::size_t, 1 + IndexOf<T, TypeList<Ts...>>::value> {};

// The member of List at position I.
template <std::size_t I, class List>
struct TypeAt;
template <std::size_t I, class... Ts>
struct TypeAt<I, TypeList<Ts...>> {
  using type = std::tuple_element_t<I, std::tuple<Ts...>>;
};

// Calls f.template operator()<T>() for the member T of List at position `index`.
template <class List, std::size_t I = 0, class F>
decltype(auto) with_type_at(std::size_t index, F&& f) {
  using T = typename TypeAt<I, List>::type;
  if constexpr (I + 1 < List::size) {
    if (index == I) return f.template operator()<T>();
    return with_type_at<List, I + 1>(index, std::forward<F>(f));
  } else {
    if (index != I) throw std::out_of_range("type index outside its list");
    return f.template operator()<T>();
  }
}

// Calls f.template operator()<I, T>() for every member T of List, at its position I, in order.
template <class List, class F>
void for_each_type(F&& f) {
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (f.template operator()<I, typename TypeAt<I, List>::type>(), ...);
  }
  (std::make_index_sequence<List::size>{});
}

// One member of a list chosen at run time, by position; equality-comparable, named by the member's
// `name`. The configuration stores its collision rule and its thermostat as such ids.
template <class List>
struct TypeId {
  std::size_t index = 0;

  [[nodiscard]] constexpr const char* name() const { return List::names[index]; }
  // The id of the member named `member` (a compile error when there is none).
  [[nodiscard]] static consteval TypeId named(std::string_view member) {
    for (std::size_t i = 0; i < List::size; ++i)
      if (member == List::names[i]) return TypeId{i};
    throw "no list member has this name";
  }
  template <class T>
  [[nodiscard]] static constexpr TypeId of() {
    return TypeId{IndexOf<T, List>::value};
  }
  // Every member, in list order.
  [[nodiscard]] static constexpr std::array<TypeId, List::size> all() {
    std::array<TypeId, List::size> out{};
    for (std::size_t i = 0; i < List::size; ++i) out[i] = TypeId{i};
    return out;
  }
  constexpr bool operator==(const TypeId&) const = default;
};

}  // namespace haff::md
