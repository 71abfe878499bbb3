#pragma once
// project/: the .linea project model (JSON, version 1) and its loading and atomic saving.

#include "math/types.h"
#include "stroke/stroke.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace linea {

/**
 * How the segment from a key to the next moves (anim/interpolation.h has the curves). The ease
 * modes are smooth segments that start (EaseIn), end (EaseOut) or start and end (EaseInOut) at
 * rest: Blender's names, "in" being the slow start of the segment.
 */
enum class Interpolation { Smooth, Linear, Step, EaseIn, EaseOut, EaseInOut };
/** Every mode, in menu order. */
inline constexpr Interpolation kInterpolations[] = {Interpolation::Smooth, Interpolation::EaseIn,
                                                    Interpolation::EaseOut, Interpolation::EaseInOut,
                                                    Interpolation::Linear, Interpolation::Step};
/** The file's id: "smooth", "linear", "step", "ease_in", "ease_out", "ease_in_out". */
const char *interpolationId(Interpolation i);
std::optional<Interpolation> interpolationFromId(std::string_view id);

/**
 * A pose as a project file stores it: root world position plus local rotations relative to rest
 * by joint name, [w, x, y, z]. Joints that are missing are at rest. Converting to and from the
 * indexed Pose needs the character's skeleton (anim/posedata.h).
 */
struct PoseData {
    Vec3 root = Vec3::Zero();
    std::map<std::string, Quat> rotations;
};

/**
 * Strokes that posed a keyframe before a pasted, mirrored or broken-down pose replaced its pose:
 * kept as the key's history, never replayed, so that the key's own strokes still replay from its
 * base pose to the pose it shows.
 */
struct ReplacedHistory {
    std::string replacedBy; ///< what replaced the pose: "paste", "paste_mirrored", "mirror", "breakdown"
    std::optional<PoseData> basePose;
    std::vector<Stroke> strokes;
};

/** A keyframe: its frame, stroke history, the pose its first stroke started from, and its pose. */
struct Keyframe {
    int frame = 0;
    Interpolation interpolation = Interpolation::Smooth; ///< towards the next key
    std::vector<Stroke> strokes;
    std::optional<PoseData> basePose;
    std::optional<PoseData> pose;
    /// The user's pins on this key (a joint held at a world position): applied to the next stroke
    /// drawn on it, which records them in its `pins`.
    std::vector<JointPin> pins;
    /// Extremities planted on the floor in this key's pose (world positions): when a neighbouring
    /// key plants the same one at the same place, every frame between keeps it there (foot lock).
    std::vector<JointPin> contacts;
    /// A breakdown: a pose between its two neighbours (anim/breakdown.h), shown smaller on the
    /// timeline. Sampled like any key.
    bool breakdown = false;
    /// Earlier stroke histories that a paste, a mirror or a breakdown replaced, oldest first.
    std::vector<ReplacedHistory> replaced;
};

/**
 * A photo or drawing shown behind the character (screen-space backdrop), for posing from a
 * reference. `path` is relative to the project file's folder (or absolute), like `character`.
 */
struct ReferenceImage {
    std::string path;
    double opacity = 0.5;     ///< 0..1
    std::optional<int> frame; ///< shown on this frame only; absent: on the whole sequence

    bool operator==(const ReferenceImage &) const = default;
};

/**
 * The camera the shot is seen from (View > Set Shot Camera): the view the animator judges the
 * sequence in, kept apart from the view they turn for depth edits. `viewport` is the view's size
 * when it was set: the shot's frame, which the reference image is fitted into.
 */
struct ShotCamera {
    Camera camera;
    Viewport viewport;
};

/**
 * Where the character stands at rest and how tall it counts, when the project keeps them from the
 * rig it was posed on (docs/project-format.md, "Changing the character"): a BVH Linea exported of
 * the mannequin has no mesh, so by itself it would stand on its toe joints, 2 cm lower than the
 * mannequin on its soles, and the floor would hold its feet otherwise. In the character's units.
 */
struct CharacterPlacement {
    double floorOffset = 0; ///< added to every root's rest height, in place of Character::floorOffset
    double height = 0;      ///< in place of Character::height: the floor's and the solver's unit
};

/** The whole .linea document. Keyframes are kept sorted by frame, frames unique. */
struct Project {
    std::string character = "builtin:mannequin";
    std::map<std::string, std::string> humanoid; ///< optional extremity override, key -> joint name
    double fps = 24;
    int length = 48;
    std::vector<Keyframe> keyframes;
    std::vector<ReferenceImage> referenceImages; ///< optional "reference_images"
    /// The floor (y = 0) is a limit of every solve: no joint goes below it. Off for a character
    /// on a ledge or a rig that does not stand.
    bool floor = true;
    std::optional<ShotCamera> shotCamera; ///< optional "shot_camera"
    /// Optional "character_placement": set by a change to the same skeleton again (anim/characterchange.h).
    std::optional<CharacterPlacement> characterPlacement;
};

constexpr int kProjectFormatVersion = 1;

} // namespace linea
