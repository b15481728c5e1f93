#pragma once
// Readable component names for assertion messages and schedule dumps, taken
// from the compiler's signature of a template function so no component needs
// registering. Namespaces are stripped ("penumbra::scene::Transform" and a test's
// "(anonymous namespace)::Transform" both print as "Transform"); template
// arguments keep theirs. Names are for people: identity is the ComponentId.
#include <cstddef>
#include <string_view>

namespace penumbra::ecs {

namespace detail {

constexpr std::string_view strip_namespaces(std::string_view name) {
  // The last "::" outside <...> and (...) separates qualifiers from the name.
  int depth = 0;
  size_t start = 0;
  for (size_t i = 0; i + 1 < name.size(); ++i) {
    char c = name[i];
    if (c == '<' || c == '(') ++depth;
    if (c == '>' || c == ')') --depth;
    if (depth == 0 && c == ':' && name[i + 1] == ':') start = i + 2;
  }
  return name.substr(start);
}

template <class T>
constexpr std::string_view raw_type_name() {
#if defined(__clang__) || defined(__GNUC__)
  // GCC: "... raw_type_name() [with T = ns::Foo; std::string_view = ...]"
  // Clang: "... raw_type_name() [T = ns::Foo]"
  std::string_view signature = __PRETTY_FUNCTION__;
  size_t begin = signature.find("T = ") + 4;
  size_t end = signature.find_first_of(";]", begin);
  return signature.substr(begin, end - begin);
#else
#error "type_name<T>() needs __PRETTY_FUNCTION__ (GCC or Clang)"
#endif
}

}  // namespace detail

template <class T>
constexpr std::string_view type_name() {
  return detail::strip_namespaces(detail::raw_type_name<T>());
}

// Evaluated at compile time, so hot paths that carry a name for a possible
// message pay nothing for it.
template <class T>
inline constexpr std::string_view kTypeName = type_name<T>();

}  // namespace penumbra::ecs
