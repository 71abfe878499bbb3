#pragma once
// Internal to project/: the fast path of reading a project's JSON text into a DOM.

#include "project/jsonlimits.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string_view>

namespace linea::projectjson {

/**
 * Parses well-formed project JSON into exactly the DOM projectdom::parse builds (stroke point
 * lists packed as binary doubles, numbers typed as nlohmann types them), about three times
 * faster. It gives up, returning nullopt, on anything it does not handle the way nlohmann does:
 * any syntax error, \u escapes, a byte-order mark, numbers outside a double, point lists that are
 * not lists of pairs, texts past the limits of jsonlimits.h. The caller then parses with projectdom::parse,
 * which alone produces error messages, so messages never depend on which path ran.
 */
std::optional<nlohmann::json> parseFast(std::string_view text, long long maxValues = jsonlimits::kMaxValues);

} // namespace linea::projectjson
