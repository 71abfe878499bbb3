#pragma once
// Internal to project/: JSON text -> nlohmann DOM, with stroke points packed as they are read.

#include "project/jsonlimits.h"
#include "util/expected.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string_view>

namespace linea::projectdom {

/**
 * Parses a project document. Points are nine in ten numbers of a big project, and a DOM node
 * per coordinate costs ~100 bytes and two allocations, so the arrays at
 * keyframes[i].strokes[j].points that are well-formed lists of [x, y] come back as one binary
 * value holding the doubles x0, y0, x1, ... (JSON text can never produce a binary value). Any
 * other shape is left as ordinary JSON, for the reader to report with its path.
 * Errors: the parser's message with line and column, or for numbers that overflow a double,
 * the field's JSON path; texts past the limits of jsonlimits.h (nesting, values, size) are
 * refused while they are read (maxValues is lower in tests only).
 */
Expected<nlohmann::json> parse(std::string_view text, long long maxValues = jsonlimits::kMaxValues);

/** Refuses a text longer than jsonlimits::kMaxTextBytes, before it is read. */
Status checkSize(std::uint64_t bytes);

} // namespace linea::projectdom
