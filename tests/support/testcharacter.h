#pragma once
// A small skinned stick figure of boxes (1.75 m, Y up, facing +Z) for canvas tests that must
// not depend on the built-in mannequin.

#include "character/character.h"

namespace linea::test {

/** Joints: pelvis, spine, head, and per side hip, knee, ankle, toe, shoulder, elbow, hand. */
Character makeBoxFigure();

} // namespace linea::test
