// JSON string quoting through nlohmann::json.
#include "apps/json_text.hpp"

#include <nlohmann/json.hpp>

namespace mpyr::apps {

std::string json_string(const std::string& text) {
  return nlohmann::json(text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace mpyr::apps
