#include "exportjob.h"

#include "anim/keyframeops.h"
#include "anim/sampler.h"
#include "io/bvhwriter.h"
#include "io/fbxwriter.h"
#include "io/gltfwriter.h"
#include "solve/strokehistory.h"

#include <cmath>
#include <filesystem>

namespace linea {

namespace {
// Sampling every frame up front is this share of an FBX or glTF export's work.
constexpr double kSamplingShare = 0.2;

Status checkRequest(const Project &project, const ExportRequest &request)
{
    if (!std::isfinite(request.fps) || request.fps < kMinFps || request.fps > kMaxFps)
        return makeError("the export frame rate must be from 1 to 1000 fps");
    if (request.firstFrame < 0 || request.lastFrame < request.firstFrame || request.lastFrame >= project.length)
        return makeError("the frame range must lie within 0 to " + std::to_string(project.length - 1) +
                         " with the first frame before the last");
    if (request.path.isEmpty())
        return makeError("choose a file to export to");
    return {};
}
} // namespace

QString exportSuffix(ExportFormat format)
{
    switch (format) {
    case ExportFormat::Fbx: return QStringLiteral("fbx");
    case ExportFormat::Glb: return QStringLiteral("glb");
    case ExportFormat::Bvh: break;
    }
    return QStringLiteral("bvh");
}

int exportFrameCount(const Project &project, const ExportRequest &request)
{
    const double step = project.fps / request.fps;
    return static_cast<int>(std::floor((request.lastFrame - request.firstFrame) / step + 1e-9)) + 1;
}

Status exportAnimation(const Project &input, const Character &character, const ExportRequest &request,
                       const ExportProgress &progress)
{
    if (Status s = checkRequest(input, request); !s)
        return s;
    Project project = input;
    if (Status s = solveMissingPoses(project, character); !s)
        return s;
    auto sequence = bakeProject(character.skeleton, project);
    if (!sequence)
        return sequence.error();
    const double step = project.fps / request.fps;
    const int frameCount = exportFrameCount(project, request);
    SamplingJob job{&*sequence, 0.0, nullptr};
    const auto sample = [&](int i, Pose &out) {
        job.frame = request.firstFrame + i * step;
        job.output = &out;
        job.run();
    };
    const std::filesystem::path path(request.path.toStdU16String());
    const auto report = [&](double fraction) { return !progress || progress(fraction); };
    if (request.format == ExportFormat::Bvh) {
        BvhWriteOptions options;
        options.fps = request.fps;
        options.progress = [&](int done, int total) { return report(double(done) / std::max(total, 1)); };
        return writeBvhFile(path, character.skeleton, frameCount, sample, options);
    }
    std::vector<Pose> frames(static_cast<size_t>(frameCount), Pose::rest(character.skeleton));
    for (int i = 0; i < frameCount; ++i) {
        sample(i, frames[i]);
        if (i % 256 == 0 && !report(kSamplingShare * i / frameCount))
            return makeError("export cancelled");
    }
    const FbxExportInput fbx{&character, frames, request.fps, 0, "Take 001"};
    const ExportProgressFn written = [&](double f) { return report(kSamplingShare + (1 - kSamplingShare) * f); };
    return request.format == ExportFormat::Fbx ? writeFbx(fbx, path, written) : writeGlb(fbx, path, written);
}

} // namespace linea
