// Typed, range-checked reading of a glTF file's raw JSON (nlohmann-json) for gltf_validate.cpp:
// every failure is an InputError naming the file and the JSON path (`meshes[0].primitives`),
// every warning a line "FILE: path: what".
#pragma once

#include <nlohmann/json.hpp>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include "kdtrace/error.h"

namespace kdtrace::gltfjson {

using json = nlohmann::json;

/// "an object", "an array", "a string", "a number", "a boolean", "null".
inline std::string typeName(const json& j) {
  switch (j.type()) {
    case json::value_t::object:
      return "an object";
    case json::value_t::array:
      return "an array";
    case json::value_t::string:
      return "a string";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::null:
      return "null";
    default:
      return "a number";
  }
}

inline std::string item(const std::string& where, std::size_t i) {
  return where + "[" + std::to_string(i) + "]";
}

inline std::string at(const std::string& where, const char* key) {
  return where.empty() ? key : where + "." + key;
}

class Checks {
 public:
  Checks(std::string file, std::vector<std::string>& warnings)
      : file_(std::move(file)), warnings_(warnings) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw InputError(file_, where + ": " + what);
  }
  void warn(const std::string& where, const std::string& what) {
    warnings_.push_back(file_ + ": " + where + ": " + what);
  }

  static const json* member(const json& obj, const char* key) {
    const auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
  }
  const json& object(const json& j, const std::string& where) const {
    if (!j.is_object()) fail(where, "expected an object, got " + typeName(j));
    return j;
  }
  const json* objectMember(const json& obj, const char* key, const std::string& where) const {
    const json* m = member(obj, key);
    return m ? &object(*m, at(where, key)) : nullptr;
  }
  const json& required(const json& obj, const char* key, const std::string& where) const {
    const json* m = member(obj, key);
    if (!m) fail(where, "missing required key \"" + std::string(key) + "\"");
    return *m;
  }
  std::size_t length(const json& obj, const char* key, const std::string& where) const {
    const json* a = member(obj, key);
    if (!a) return 0;
    if (!a->is_array()) fail(at(where, key), "expected an array, got " + typeName(*a));
    return a->size();
  }
  /// Calls `check(element, path)` for each element of the array obj[key], when present.
  template <class F>
  void each(const json& obj, const char* key, const std::string& where, F check) const {
    length(obj, key, where);
    if (const json* a = member(obj, key))
      for (std::size_t i = 0; i < a->size(); ++i) check((*a)[i], item(at(where, key), i));
  }

  std::int64_t integer(const json& j, const std::string& where, std::int64_t lo) const {
    if (!j.is_number_integer()) fail(where, "expected an integer, got " + typeName(j));
    if (j.is_number_unsigned() && j.get<std::uint64_t>() > std::uint64_t(INT64_MAX))
      fail(where, "integer " + j.dump() + " out of range");
    const std::int64_t v = j.get<std::int64_t>();
    if (v < lo) fail(where, "must be at least " + std::to_string(lo) + ", got " + j.dump());
    return v;
  }
  void optInteger(const json& obj, const char* key, const std::string& where, std::int64_t lo) {
    if (const json* v = member(obj, key)) integer(*v, at(where, key), lo);
  }
  void oneOf(const json& obj, const char* key, const std::string& where, bool need,
             std::initializer_list<std::int64_t> allowed) const {
    const json* v = need ? &required(obj, key, where) : member(obj, key);
    if (v && std::find(allowed.begin(), allowed.end(), integer(*v, at(where, key), INT64_MIN)) ==
                 allowed.end())
      fail(at(where, key), "unknown value " + v->dump());
  }
  void index(const json& j, const std::string& where, const char* array) {
    if (!j.is_number_integer()) fail(where, "expected an index (an integer), got " + typeName(j));
    const bool negative = !j.is_number_unsigned() && j.get<std::int64_t>() < 0;
    if (negative || j.get<std::uint64_t>() >= count_[array])
      fail(where, "index " + j.dump() + " out of range (" + std::to_string(count_[array]) + " " +
                      array + ")");
  }
  void optIndex(const json& obj, const char* key, const std::string& where, const char* array) {
    if (const json* v = member(obj, key)) index(*v, at(where, key), array);
  }
  double number(const json& j, const std::string& where) const {
    if (!j.is_number()) fail(where, "expected a number, got " + typeName(j));
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(where, "number is not finite");
    return v;
  }
  void optNumber(const json& obj, const char* key, const std::string& where, double lo = -HUGE_VAL,
                 bool need = false) const {
    const json* v = need ? &required(obj, key, where) : member(obj, key);
    if (v && number(*v, at(where, key)) < lo)
      fail(at(where, key), "must be at least " + std::to_string(lo) + ", got " + v->dump());
  }
  void numbers(const json& obj, const char* key, const std::string& where, std::size_t n) const {
    const json* a = member(obj, key);
    if (!a) return;
    if (!a->is_array() || a->size() != n)
      fail(at(where, key),
           "expected an array of " + std::to_string(n) + " numbers, got " +
               (a->is_array() ? std::to_string(a->size()) + " elements" : typeName(*a)));
    for (std::size_t i = 0; i < n; ++i) number((*a)[i], item(at(where, key), i));
  }
  std::string string(const json& j, const std::string& where) const {
    if (!j.is_string()) fail(where, "expected a string, got " + typeName(j));
    return j.get<std::string>();
  }

 protected:
  std::string file_;
  std::vector<std::string>& warnings_;
  /// The length of each top-level array that indices point into.
  std::map<std::string, std::size_t> count_;
};

}  // namespace kdtrace::gltfjson
