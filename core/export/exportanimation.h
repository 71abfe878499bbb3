#pragma once
// export/: turning a project into an animation file: formats, units and presets, sampling.

#include "character/character.h"
#include "export/exportunits.h"
#include "io/fbxwriter.h"
#include "project/project.h"

#include <filesystem>
#include <string>
#include <vector>

namespace linea {

/** What to export: project frames first..last (inclusive), resampled at fps, in `units`. */
struct ExportSettings {
    ExportFormat format = ExportFormat::Bvh;
    std::filesystem::path path;
    int firstFrame = 0;
    int lastFrame = 0;
    double fps = 24;
    ExportUnits units = ExportUnits::Default;
};

/** A joint the file names differently from the rig (BVH readers take only [A-Za-z0-9_] names). */
struct JointRename {
    std::string from, to;
};

/** What an export wrote. */
struct ExportSummary {
    int frames = 0;
    FileUnits units;
    std::vector<JointRename> renames;
    int keyframesAtRest = 0; ///< keyframes with neither a pose nor strokes, written at rest
};

/** Frames the file will hold: output frame i is at time i / fps from firstFrame. */
int exportFrameCount(const Project &project, const ExportSettings &settings);

/** The frame range and rate make sense for the project, and there is a path. */
Status checkExportSettings(const Project &project, const ExportSettings &settings);

/**
 * Samples the project (keyframes with strokes but no pose are solved first) and writes the file
 * atomically: on an error or a cancel no partial file is left and a previous file stays. Every
 * frame's joints are where Linea shows them, times the units' scale (the root's world position
 * included: BVH puts it in the root's position channels). A cancel is the Error
 * "export cancelled".
 */
Expected<ExportSummary> exportAnimation(const Project &project, const Character &character,
                                        const ExportSettings &settings, const ExportProgressFn &progress = {});

} // namespace linea
