#pragma once
// export/: exporting the document's animation to BVH, FBX and glTF, and the dialogs around it.

#include "character/character.h"
#include "project/project.h"
#include "util/expected.h"

#include <QString>

#include <functional>

namespace linea {

enum class ExportFormat { Bvh, Fbx, Glb };

/** The file suffix of a format, without the dot: "bvh", "fbx", "glb". */
QString exportSuffix(ExportFormat format);

/** What to export: project frames first..last (inclusive), resampled at fps. */
struct ExportRequest {
    ExportFormat format = ExportFormat::Bvh;
    QString path;
    int firstFrame = 0;
    int lastFrame = 0;
    double fps = 24;
};

/** Called with the fraction done (0..1); returning false cancels. */
using ExportProgress = std::function<bool(double fraction)>;

/** Number of frames the file will hold: output frame i is at time i / fps from firstFrame. */
int exportFrameCount(const Project &project, const ExportRequest &request);

/**
 * Samples the project as linea-cli export does (keyframes with strokes but no pose are solved
 * first) and writes the file atomically: on an error or a cancel no partial file is left and a
 * previous file stays. Errors are core's messages; a cancel is "export cancelled".
 */
Status exportAnimation(const Project &project, const Character &character, const ExportRequest &request,
                       const ExportProgress &progress = {});

} // namespace linea
