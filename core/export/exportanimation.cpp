#include "export/exportanimation.h"

#include "anim/keyframeops.h"
#include "anim/sampler.h"
#include "io/bvhwriter.h"
#include "io/gltfwriter.h"
#include "solve/strokehistory.h"

#include <algorithm>
#include <cmath>

namespace linea {

namespace {

// Sampling every frame up front is this share of an FBX or glTF export's work.
constexpr double kSamplingShare = 0.2;

std::vector<JointRename> bvhRenames(const Skeleton &skeleton)
{
    std::vector<JointRename> renames;
    const std::vector<std::string> names = bvhJointNames(skeleton);
    for (int j = 0; j < skeleton.size(); ++j)
        if (names[j] != skeleton.names[j])
            renames.push_back({skeleton.names[j], names[j]});
    return renames;
}

/** Output frame i of the settings' range, sampled from the baked sequence and scaled. */
class FrameSampler
{
public:
    FrameSampler(const BakedSequence &sequence, double first, double step, double scale)
        : mJob{&sequence, 0.0, nullptr}, mFirst(first), mStep(step), mScale(scale)
    {
    }
    void operator()(int i, Pose &out)
    {
        mJob.frame = mFirst + i * mStep;
        mJob.output = &out;
        mJob.run();
        out.root *= mScale;
    }

private:
    SamplingJob mJob;
    double mFirst, mStep, mScale;
};

} // namespace

int exportFrameCount(const Project &project, const ExportSettings &settings)
{
    const double step = project.fps / settings.fps;
    return static_cast<int>(std::floor((settings.lastFrame - settings.firstFrame) / step + 1e-9)) + 1;
}

Status checkExportSettings(const Project &project, const ExportSettings &settings)
{
    if (!std::isfinite(settings.fps) || settings.fps < kMinFps || settings.fps > kMaxFps)
        return makeError("the export frame rate must be from 1 to 1000 fps");
    if (settings.firstFrame < 0 || settings.lastFrame < settings.firstFrame || settings.lastFrame >= project.length)
        return makeError("the frame range must lie within 0 to " + std::to_string(project.length - 1) +
                         " with the first frame before the last");
    if (settings.path.empty())
        return makeError("choose a file to export to");
    return {};
}

Expected<ExportSummary> exportAnimation(const Project &input, const Character &character,
                                        const ExportSettings &settings, const ExportProgressFn &progress)
{
    if (Status s = checkExportSettings(input, settings); !s)
        return s.error();
    auto units = resolveUnits(character, settings.format, settings.units);
    if (!units)
        return units.error();
    Project project = input;
    if (Status s = solveMissingPoses(project, character); !s)
        return s.error();
    ExportSummary summary;
    summary.units = *units;
    auto sequence = bakeProject(character, project, &summary.keyframesAtRest);
    if (!sequence)
        return sequence.error();
    summary.frames = exportFrameCount(project, settings);
    FrameSampler sample(*sequence, settings.firstFrame, project.fps / settings.fps, units->scale);
    const auto report = [&](double fraction) { return !progress || progress(fraction); };

    Status written;
    if (settings.format == ExportFormat::Bvh) {
        summary.renames = bvhRenames(character.skeleton);
        BvhWriteOptions options;
        options.fps = settings.fps;
        options.progress = [&](int done, int total) { return report(double(done) / std::max(total, 1)); };
        written = writeBvhFile(settings.path, scaledSkeleton(character.skeleton, units->scale), summary.frames,
                               std::ref(sample), options);
    } else {
        const Character scaled = scaledCharacter(character, units->scale);
        std::vector<Pose> frames(static_cast<size_t>(summary.frames), Pose::rest(character.skeleton));
        for (int i = 0; i < summary.frames; ++i) {
            sample(i, frames[i]);
            if (i % 256 == 0 && !report(kSamplingShare * i / summary.frames))
                return makeError("export cancelled");
        }
        FbxExportInput in{&scaled, frames, settings.fps, 0, "Take 001"};
        in.metresPerUnit = units->metresPerUnit;
        const ExportProgressFn rest = [&](double f) { return report(kSamplingShare + (1 - kSamplingShare) * f); };
        written = settings.format == ExportFormat::Fbx ? writeFbx(in, settings.path, rest)
                                                       : writeGlb(in, settings.path, rest);
    }
    if (!written)
        return written.error();
    return summary;
}

} // namespace linea
