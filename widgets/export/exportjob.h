#pragma once
// export/: exporting the document's animation to BVH, FBX and glTF, and the dialogs around it.

#include "export/exportanimation.h"

#include <QString>

#include <functional>

namespace linea {

/** The file suffix of a format, without the dot: "bvh", "fbx", "glb". */
QString exportSuffix(ExportFormat format);

/** What the app exports: core's ExportSettings with the file name as the user typed it. */
struct ExportRequest {
    ExportFormat format = ExportFormat::Bvh;
    QString path;
    int firstFrame = 0;
    int lastFrame = 0;
    double fps = 24;
    ExportUnits units = ExportUnits::Default;

    ExportSettings settings() const;
};

/** Called with the fraction done (0..1); returning false cancels. */
using ExportProgress = std::function<bool(double fraction)>;

/** Number of frames the file will hold: output frame i is at time i / fps from firstFrame. */
int exportFrameCount(const Project &project, const ExportRequest &request);

/** Core's exportAnimation (export/exportanimation.h) for a request. */
Expected<ExportSummary> exportAnimation(const Project &project, const Character &character,
                                        const ExportRequest &request, const ExportProgress &progress = {});

} // namespace linea
