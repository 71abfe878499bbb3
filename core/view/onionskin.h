#pragma once
// view/: what the canvas shows, computed without a window or GL (orbit camera, scene and overlay
// geometry, onion-skin ghosts); the widgets upload and draw it.

#include "project/project.h"
#include "skeleton/skeleton.h"

#include <vector>

namespace linea {

/** Onion skin: translucent ghosts of the keyframes before and after the current frame (the
 * preferences store it: Settings::onionSkin). */
struct OnionSkinSettings {
    bool enabled = false;
    int before = 1;        ///< keyframes shown before the current frame
    int after = 1;         ///< and after it
    double opacity = 0.35; ///< of the nearest ghost; farther ones fade

    static constexpr int kMaxFrames = 10;
};

struct OnionGhost {
    int frame = 0;
    bool before = true; ///< earlier than the current frame (tinted cool) or later (warm)
    float opacity = 0;
    std::vector<RigidTransform> skinning;
};

/** The ghosts to draw at currentFrame: the nearest keyframes on each side, final poses. */
std::vector<OnionGhost> onionGhosts(const Project &project, const Skeleton &skeleton, int currentFrame,
                                    const OnionSkinSettings &settings);

} // namespace linea
