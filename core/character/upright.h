#pragma once
// character/: standing up a humanoid whose file lays it down (docs/conventions.md, "World").

#include "character/character.h"

namespace linea {

/**
 * A humanoid's rest up direction (unit): the mean of feet midpoint -> head and root -> head, each
 * normalised, so that neither a wide stance nor a long neck tips it. Zero when both are degenerate.
 */
Vec3 restUp(const Skeleton &skeleton, const HumanoidMap &map);

/**
 * The axis-aligned turn that stands a humanoid up: identity when the world axis nearest to its up
 * is +Y (its up within 45 degrees of +Y, or a little more); else the quarter turn that takes that
 * axis to +Y, or, for a humanoid standing on its head, the half turn about the horizontal axis it
 * faces (`facing`, the chest's direction), so that it still faces that way.
 */
Quat uprightTurn(const Vec3 &up, const Vec3 &facing);

/**
 * Stands a humanoid up when its rest lies or hangs head down (uprightTurn is not identity): the
 * floor offset is taken out, then every root joint's rest rotation and translation and the
 * bind-pose vertices and normals are turned about the file's origin, and the turn is composed onto
 * Character::uprightRotation. Skinning (world_pose * world_rest^-1) deforms the mesh as before.
 * The caller stands it on the floor again. Does nothing for a non-humanoid or a standing one, so a
 * second finish changes nothing.
 */
void standUpright(Character &character);

} // namespace linea
