// Typed, range-checked access to the values of a JSON scene (nlohmann-json), shared by the files
// that read parts of it: every failure is an InputError naming the file and the key path.
#pragma once

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

#include "kdtrace/error.h"

namespace kdtrace::jsonscene {

using json = nlohmann::json;

/// Typed, range-checked access to JSON values. `where` is the key path used in messages.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw InputError(file_, where + ": " + what);
  }

  /// `j` must be an object whose keys are all in `allowed`.
  void keys(const json& j, const std::string& where,
            std::initializer_list<std::string_view> allowed) const {
    if (!j.is_object()) fail(where, "expected an object, got " + std::string(j.type_name()));
    for (const auto& [key, value] : j.items())
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
        fail(where, "unknown key \"" + key + "\"");
  }

  static std::string at(const std::string& where, const std::string& key) {
    return where.empty() ? key : where + "." + key;
  }

  float number(const json& j, const std::string& where) const {
    if (!j.is_number()) fail(where, "expected a number, got " + std::string(j.type_name()));
    const float v = j.get<float>();
    if (!std::isfinite(v)) fail(where, "number is not finite (or too large for a float)");
    return v;
  }

  int integer(const json& j, const std::string& where) const {
    if (!j.is_number_integer())
      fail(where, "expected an integer, got " + std::string(j.type_name()));
    const auto v = j.get<std::int64_t>();
    if (v < -(1ll << 31) || v >= (1ll << 31)) fail(where, "integer out of range");
    return int(v);
  }

  bool boolean(const json& j, const std::string& where) const {
    if (!j.is_boolean()) fail(where, "expected true or false, got " + std::string(j.type_name()));
    return j.get<bool>();
  }

  std::string string(const json& j, const std::string& where) const {
    if (!j.is_string()) fail(where, "expected a string, got " + std::string(j.type_name()));
    return j.get<std::string>();
  }

  template <int N>
  glm::vec<N, float> vec(const json& j, const std::string& where) const {
    if (!j.is_array() || j.size() != N)
      fail(where, "expected an array of " + std::to_string(N) + " numbers");
    glm::vec<N, float> v;
    for (int i = 0; i < N; ++i) v[i] = number(j[i], where + "[" + std::to_string(i) + "]");
    return v;
  }

  /// An RGB triple, or one number for grey; every channel must be in [lo, hi].
  glm::vec3 colour(const json& j, const std::string& where, float lo = 0.0f,
                   float hi = std::numeric_limits<float>::infinity()) const {
    if (!j.is_number() && !j.is_array())
      fail(where, "expected a number or an array of 3 numbers, got " + std::string(j.type_name()));
    const glm::vec3 c = j.is_number() ? glm::vec3(number(j, where)) : vec<3>(j, where);
    for (int i = 0; i < 3; ++i)
      if (!(c[i] >= lo && c[i] <= hi))
        fail(where, "channel " + std::to_string(i) + " = " + std::to_string(c[i]) +
                        " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return c;
  }

  /// A number, or a vec3 (for scale and size).
  glm::vec3 numberOrVec3(const json& j, const std::string& where) const {
    return j.is_number() ? glm::vec3(number(j, where)) : vec<3>(j, where);
  }

  const json& required(const json& obj, const std::string& key, const std::string& where) const {
    const auto it = obj.find(key);
    if (it == obj.end()) fail(where, "missing required key \"" + key + "\"");
    return *it;
  }

 private:
  std::string file_;
};

inline const json* find(const json& obj, const char* key) {
  const auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

}  // namespace kdtrace::jsonscene
