#pragma once
// Enum <-> name pairs kept in one table: parse, to_string, the list of allowed names and the error message
// for an unknown name all come from the same rows, so a new value is one row.
//
//   inline constexpr EnumNames<Boundary, 2> boundary_names{"boundary kind",
//                                                         {{{Boundary::periodic, "periodic"},
//                                                           {Boundary::walls, "walls"}}}};
//   boundary_names.parse("walls");  // Boundary::walls; "box" -> InputError
//                                   // "boundary kind 'box': allowed are periodic, walls"
#include "core/errors.hpp"

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace wetdem {

template <class Enum> struct EnumName {
  Enum value;
  std::string_view name;
};

template <class Enum, std::size_t N> struct EnumNames {
  std::string_view what; // what the names name, for messages: "boundary kind"
  std::array<EnumName<Enum>, N> rows;

  // The value of `name`; nothing when the table has no such name (the caller writes its own message).
  constexpr std::optional<Enum> find(std::string_view name) const {
    for (const auto& r : rows)
      if (r.name == name) return r.value;
    return std::nullopt;
  }
  // InputError "<what> '<name>': allowed are <names>" for a name not in the table.
  Enum parse(std::string_view name) const {
    if (const auto v = find(name)) return *v;
    throw InputError(std::string(what) + " '" + std::string(name) + "': allowed are " + allowed());
  }
  constexpr std::string_view name(Enum value) const {
    for (const auto& r : rows)
      if (r.value == value) return r.name;
    return "?";
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& r : rows)
      out.emplace_back(r.name);
    return out;
  }
  // "a, b, c"
  std::string allowed() const {
    std::string out;
    for (const auto& r : rows)
      out += (out.empty() ? "" : ", ") + std::string(r.name);
    return out;
  }
};

} // namespace wetdem
