// FLUIDBED_JSON_MEMBERS(Type, a, b, ...): to_json / from_json of a struct, every member listed
// by name, for nlohmann::json (written where the declarations of the pair stand: the
// codecs of app/experiments/codec.cpp and app/precision/unit_store.cpp).
#pragma once

#include <nlohmann/json.hpp>

#define FLUIDBED_JSON_MEMBERS(Type, ...)                                         \
  void to_json(nlohmann::json& nlohmann_json_j, const Type& nlohmann_json_t) {   \
    NLOHMANN_JSON_EXPAND(NLOHMANN_JSON_PASTE(NLOHMANN_JSON_TO, __VA_ARGS__))     \
  }                                                                              \
  void from_json(const nlohmann::json& nlohmann_json_j, Type& nlohmann_json_t) { \
    NLOHMANN_JSON_EXPAND(NLOHMANN_JSON_PASTE(NLOHMANN_JSON_FROM, __VA_ARGS__))   \
  }
