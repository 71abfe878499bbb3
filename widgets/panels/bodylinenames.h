#pragma once
// panels/: dock widgets beside the canvas. Readable, translated names of extremities and body lines.

#include "skeleton/humanoid.h"

#include <QString>

#include <string>

namespace linea {

/** "Head", "Left hand", ... (translated). */
QString extremityName(Extremity extremity);

/**
 * "Head – Left foot" for the ten humanoid ids (docs/conventions.md), the id itself for the
 * leaf-to-leaf lines of other rigs (their ids are joint names).
 */
QString bodyLineName(const std::string &id);

} // namespace linea
