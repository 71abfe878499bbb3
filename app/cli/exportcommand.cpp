// linea-cli export: samples a project's sequence and writes it as BVH, binary FBX or glTF (.glb).
#include "cli/args.h"
#include "cli/commands.h"

#include "anim/projectcharacter.h"
#include "character/character.h"
#include "anim/keyframeops.h"
#include "export/exportanimation.h"
#include "project/projectio.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <unistd.h>

namespace linea::cli {

namespace {

const char *kUsage = R"(usage: linea-cli export IN.linea -o OUT.bvh|OUT.fbx|OUT.glb [--units m|cm|source]
                       [--fps N] [--range A:B]

Samples every frame of the sequence and writes it for Maya, Blender and MotionBuilder.
  -o, --output FILE  the file to write; its extension picks the format: .bvh,
                     .fbx (binary FBX 7.4) or .glb (binary glTF 2.0)
  --units U          the unit of the file's numbers: cm (what Maya and MotionBuilder
                     expect; the default for BVH and FBX), m (Blender; always for .glb),
                     or source (the rig's own). A rig whose file does not say its unit
                     (a BVH rig) keeps its own numbers: it cannot be converted.
  --fps N            frames per second of the file (default: the project's); other rates
                     resample the sequence in time
  --range A:B        project frames A to B, inclusive (default 0:length-1)
The file is written atomically: on any error no file (or the previous one) is left.
BVH joint names keep to letters, digits and _ (mixamorig:Hips becomes mixamorig_Hips);
each rename is listed on stderr.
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

} // namespace

int runExport(const std::vector<std::string> &argv)
{
    Args args({"-o", "--output", "--fps", "--range", "--units"}, {});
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
    const auto format = exportFormatForPath(outPath.string());
    std::string extension = outPath.extension().string();
    for (char &c : extension)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (extension == ".gltf")
        return badInput("text glTF is not written; use a .glb file name for binary glTF");
    if (!format)
        return badInput("cannot tell the format of " + outPath.string() + "; use a .bvh, .fbx or .glb file name");
    const auto units = args.value("--units") ? parseUnits(*args.value("--units")) : ExportUnits::Default;
    if (!units || (*units == ExportUnits::Default && args.value("--units")))
        return badInput("--units must be m, cm or source");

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

    auto character = loadProjectCharacter(*project, inPath.parent_path());
    if (!character)
        return badInput(character.message());
    const ExportSettings settings{*format, outPath, range->first, range->last, *outFps, *units};
    const int frameCount = exportFrameCount(*project, settings);
    if (frameCount > kMaxExportFrames)
        return badInput("that is " + std::to_string(frameCount) + " frames; export at most " +
                        std::to_string(kMaxExportFrames) + " at a time (use --range or a lower --fps)");
    const bool tty = ::isatty(STDERR_FILENO) == 1;
    const ExportProgressFn progress = [tty](double fraction) {
        if (tty)
            std::cerr << "\rexporting " << static_cast<int>(fraction * 100) << "%" << (fraction >= 1 ? "\n" : "")
                      << std::flush;
        return true;
    };
    auto summary = exportAnimation(*project, *character, settings, progress);
    if (!summary)
        return badInput(summary.message());
    for (const JointRename &r : summary->renames)
        std::cerr << "note: joint '" << r.from << "' is '" << r.to << "' in the BVH file\n";
    if (summary->keyframesAtRest > 0)
        std::cerr << "warning: " << summary->keyframesAtRest
                  << " keyframe(s) have no pose and no strokes; exported at rest\n";
    std::cout << "wrote " << outPath.string() << ": " << summary->frames << " frames at " << *outFps << " fps, "
              << describeFileUnit(summary->units) << "\n";
    return kExitOk;
}

} // namespace linea::cli
