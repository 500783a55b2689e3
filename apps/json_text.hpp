// JSON text for the commands that write it by hand (their output is flat enough that a string
// builder is clearer than a library).
#pragma once

#include <string>

namespace mpyr::apps {

// `text` as a quoted JSON string: quotes and backslashes escaped, \n and \t short, other control
// characters as \u00XX.
std::string json_string(const std::string& text);

}  // namespace mpyr::apps
