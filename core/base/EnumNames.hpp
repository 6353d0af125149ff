// Names of enumerations as data: one table {value, "name"} per enumeration, kept beside the
// enumeration it names, gives the scene rule's `choices` (core/scene/SceneSpec.cpp), the reader's
// string → enum (core/scene/Scene.cpp) and the enum → string of summaries and messages. One
// generic lookup serves every table.
#pragma once
#include <array>
#include <optional>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace ancf {

/// One row of a name table: an enumerator and its name in scenes, JSON and messages.
template <class E>
struct EnumName {
  E value;
  const char* name;
};

/// The names of a table, in its order (a rule's `choices`).
template <class E, size_t N>
std::vector<std::string> namesOf(const std::array<EnumName<E>, N>& table) {
  std::vector<std::string> out;
  for (const EnumName<E>& row : table) out.push_back(row.name);
  return out;
}

/// The enumerator named `name`; std::invalid_argument where the table has no such name (the
/// scene's rules refuse unknown names before a reader looks one up).
template <class E, size_t N>
E valueOf(const std::array<EnumName<E>, N>& table, std::string_view name) {
  for (const EnumName<E>& row : table)
    if (name == row.name) return row.value;
  throw std::invalid_argument("unknown name \"" + std::string(name) + "\"");
}

/// The enumerator named `name`, or none where the table has no such name (for words read
/// from files, which a reader must refuse with its own sentence).
template <class E, size_t N>
std::optional<E> findValue(const std::array<EnumName<E>, N>& table, std::string_view name) {
  for (const EnumName<E>& row : table)
    if (name == row.name) return row.value;
  return std::nullopt;
}

/// The name of an enumerator ("?" where the table lacks it).
template <class E, size_t N>
const char* nameOf(const std::array<EnumName<E>, N>& table, E value) {
  for (const EnumName<E>& row : table)
    if (row.value == value) return row.name;
  return "?";
}

}  // namespace ancf
