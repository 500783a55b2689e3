// JSON text for the commands that write their output piece by piece: strings quoted by nlohmann's
// json (Debian's nlohmann-json3-dev). The writers keep building the documents themselves where the
// layout or the numbers' fixed precision is part of what they print (one-line log records,
// "%.4f" tables that tests and docs read), which nlohmann's dump cannot reproduce: it writes
// numbers in their shortest form and either one line or one value per line.
#pragma once

#include <string>

namespace mpyr::apps {

// `text` as a quoted JSON string: quotes, backslashes and control characters escaped (\n, \t, \r,
// \b, \f short, others as \u00XX); UTF-8 passes through, invalid bytes become U+FFFD.
std::string json_string(const std::string& text);

}  // namespace mpyr::apps
