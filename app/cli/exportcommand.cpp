// linea-cli export: samples a project's sequence and writes it as BVH, binary FBX or glTF (.glb).
#include "cli/args.h"
#include "cli/commands.h"

#include "anim/keyframeops.h"
#include "anim/sampler.h"
#include "character/character.h"
#include "io/bvhwriter.h"
#include "io/fbxwriter.h"
#include "io/gltfwriter.h"
#include "project/projectio.h"
#include "solve/strokehistory.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <unistd.h>

namespace linea::cli {

namespace {

const char *kUsage = R"(usage: linea-cli export IN.linea -o OUT.bvh|OUT.fbx|OUT.glb [--fps N] [--range A:B]

Samples every frame of the sequence and writes it for Maya, Blender and MotionBuilder.
  -o, --output FILE  the file to write; its extension picks the format: .bvh,
                     .fbx (binary FBX 7.4) or .glb (binary glTF 2.0)
  --fps N            frames per second of the file (default: the project's); other rates
                     resample the sequence in time
  --range A:B        project frames A to B, inclusive (default 0:length-1)
The file is written atomically: on any error no file (or the previous one) is left.
)";

constexpr int kMaxExportFrames = 10000000;

struct Range {
    int first = 0;
    int last = 0;
};

std::optional<int> parseInt(const std::string &s)
{
    size_t used = 0;
    try {
        const int v = std::stoi(s, &used);
        if (used == s.size())
            return v;
    } catch (...) {
    }
    return std::nullopt;
}

Expected<Range> parseRange(const std::string &text, int length)
{
    const size_t colon = text.find(':');
    const auto a = colon == std::string::npos ? std::nullopt : parseInt(text.substr(0, colon));
    const auto b = colon == std::string::npos ? std::nullopt : parseInt(text.substr(colon + 1));
    if (!a || !b)
        return makeError("--range needs two frames A:B, e.g. --range 0:47");
    if (*a < 0 || *b < *a || *b >= length)
        return makeError("--range " + text + " must satisfy 0 <= A <= B <= " + std::to_string(length - 1) +
                         " (the sequence has " + std::to_string(length) + " frames)");
    return Range{*a, *b};
}

Expected<double> parseFps(const std::string &text)
{
    double fps = 0;
    size_t used = 0;
    try {
        fps = std::stod(text, &used);
    } catch (...) {
        used = 0;
    }
    if (used != text.size() || !std::isfinite(fps) || fps < kMinFps || fps > kMaxFps)
        return makeError("--fps must be a number from 1 to 1000");
    return fps;
}

std::string lowerExtension(const std::filesystem::path &p)
{
    std::string ext = p.extension().string();
    for (char &c : ext)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}


Status exportBvh(const std::filesystem::path &outPath, const Character &character, int frameCount,
                 const BvhFrameSource &sample, double fps, bool tty)
{
    BvhWriteOptions options;
    options.fps = fps;
    options.progress = [tty](int done, int total) {
        if (tty)
            std::cerr << "\rexporting frame " << done << " of " << total << (done == total ? "\n" : "")
                      << std::flush;
        return true;
    };
    return writeBvhFile(outPath, character.skeleton, frameCount, sample, options);
}

/** FBX and glTF take every frame's pose up front. */
Status exportSampled(const std::filesystem::path &outPath, const std::string &ext, const Character &character,
                     int frameCount, const BvhFrameSource &sample, double fps, bool tty)
{
    std::vector<Pose> frames(static_cast<size_t>(frameCount), Pose::rest(character.skeleton));
    for (int i = 0; i < frameCount; ++i)
        sample(i, frames[i]);
    const FbxExportInput input{&character, frames, fps, 0, "Take 001"};
    const ExportProgressFn progress = [tty](double fraction) {
        if (tty)
            std::cerr << "\rexporting " << static_cast<int>(fraction * 100) << "%" << (fraction >= 1 ? "\n" : "")
                      << std::flush;
        return true;
    };
    return ext == ".fbx" ? writeFbx(input, outPath, progress) : writeGlb(input, outPath, progress);
}

} // namespace

int runExport(const std::vector<std::string> &argv)
{
    Args args({"-o", "--output", "--fps", "--range"}, {});
    if (!args.parse(argv))
        return badInput(args.error());
    if (args.has("--help") || args.has("-h")) {
        std::cout << kUsage;
        return kExitOk;
    }
    if (args.positionals().size() != 1)
        return badInput("export needs one project file (see --help)");
    const auto output = args.value("-o") ? args.value("-o") : args.value("--output");
    if (!output || output->empty())
        return badInput("export needs an output file: -o OUT.bvh");
    const std::filesystem::path outPath = *output;
    const std::string ext = lowerExtension(outPath);
    if (ext == ".gltf")
        return badInput("text glTF is not written; use a .glb file name for binary glTF");
    if (ext != ".bvh" && ext != ".fbx" && ext != ".glb")
        return badInput("cannot tell the format of " + outPath.string() + "; use a .bvh, .fbx or .glb file name");

    const std::filesystem::path inPath = args.positionals()[0];
    auto project = loadProject(inPath);
    if (!project)
        return badInput(project.message());
    auto outFps = args.value("--fps") ? parseFps(*args.value("--fps")) : Expected<double>(project->fps);
    if (!outFps)
        return badInput(outFps.message());
    auto range = args.value("--range") ? parseRange(*args.value("--range"), project->length)
                                       : Expected<Range>(Range{0, project->length - 1});
    if (!range)
        return badInput(range.message());

    auto character = loadCharacter(project->character, inPath.parent_path(), project->humanoid);
    if (!character)
        return badInput(character.message());
    if (Status s = solveMissingPoses(*project, *character); !s)
        return badInput(s.message());
    int missing = 0;
    auto sequence = bakeProject(character->skeleton, *project, &missing);
    if (!sequence)
        return badInput(sequence.message());

    // Output frame i is at time i / outFps from the range's start: project frame first + i * fps / outFps.
    const double step = project->fps / *outFps;
    const int frameCount = static_cast<int>(std::floor((range->last - range->first) / step + 1e-9)) + 1;
    if (frameCount > kMaxExportFrames)
        return badInput("that is " + std::to_string(frameCount) + " frames; export at most " +
                        std::to_string(kMaxExportFrames) + " at a time (use --range or a lower --fps)");
    const bool tty = ::isatty(STDERR_FILENO) == 1;
    SamplingJob job{&*sequence, 0.0, nullptr};
    const auto sample = [&](int i, Pose &out) {
        job.frame = range->first + i * step;
        job.output = &out;
        job.run();
    };
    const Status written = ext == ".bvh" ? exportBvh(outPath, *character, frameCount, sample, *outFps, tty)
                                         : exportSampled(outPath, ext, *character, frameCount, sample, *outFps, tty);
    if (!written)
        return badInput(written.message());
    if (missing > 0)
        std::cerr << "warning: " << missing << " keyframe(s) have no pose and no strokes; exported at rest\n";
    std::cout << "wrote " << outPath.string() << ": " << frameCount << " frames at " << *outFps << " fps\n";
    return kExitOk;
}

} // namespace linea::cli
