// linea-cli bench, large-project section (issue 7): saving and loading 2,000 keyframes of five
// 60-point strokes each, and the memory that takes.
#include "cli/bench.h"

#include "anim/posedata.h"
#include "character/character.h"
#include "project/projectio.h"
#include "util/childprocess.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <unistd.h>

namespace linea::cli {

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

double cpuMs()
{
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

// A fixed LCG: the same project every run, with full-precision doubles (the worst case to print
// and to parse, as mouse positions scaled by a device pixel ratio are).
class Numbers
{
public:
    double next()
    {
        mSeed = mSeed * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<double>(mSeed >> 11) / static_cast<double>(1ull << 53);
    }

private:
    std::uint64_t mSeed = 42;
};

PoseData randomPose(const Skeleton &skeleton, Numbers &n)
{
    PoseData pose;
    pose.root = Vec3(n.next() - 0.5, 0.9 + 0.1 * n.next(), n.next() - 0.5);
    for (const std::string &name : skeleton.names)
        pose.rotations.emplace(name, Quat(Eigen::AngleAxisd(n.next(), Vec3(n.next(), 1, n.next()).normalized())));
    return pose;
}

/** keyframes x 5 strokes x 60 points, each keyframe with a full base pose and pose. */
Project largeProject(const Skeleton &skeleton, int keyframes)
{
    Numbers n;
    Project p;
    p.length = keyframes * 2;
    p.keyframes.resize(keyframes);
    for (int k = 0; k < keyframes; ++k) {
        Keyframe &key = p.keyframes[k];
        key.frame = 2 * k;
        key.strokes.resize(5);
        for (Stroke &s : key.strokes) {
            s.camera.eye = Vec3(4 * n.next() - 2, 1 + n.next(), 4);
            s.points.resize(60);
            for (Vec2 &pt : s.points)
                pt = Vec2(n.next() * 1280, n.next() * 720);
            s.result = StrokeResult{"head-left_foot", n.next() < 0.5, n.next()};
        }
        key.basePose = randomPose(skeleton, n);
        key.pose = randomPose(skeleton, n);
    }
    return p;
}

struct ProjectFigures {
    double saveMs = 0, loadMs = 0, saveCpuMs = 0, loadCpuMs = 0, megabytes = 0;
    bool ok = true;
};

// Runs in a child process so that its peak RSS is the project's alone.
ProjectFigures measureProject(int runs)
{
    ProjectFigures f;
    const Project project = largeProject(makeMannequin().skeleton, 2000);
    const auto path =
        std::filesystem::temp_directory_path() / ("linea_bench_" + std::to_string(::getpid()) + ".linea");
    std::vector<double> save, load, saveCpu, loadCpu;
    for (int r = 0; r < runs && f.ok; ++r) {
        auto start = Clock::now();
        double cpu = cpuMs();
        f.ok = f.ok && saveProject(project, path).ok();
        save.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
        saveCpu.push_back(cpuMs() - cpu);
        start = Clock::now();
        cpu = cpuMs();
        const Expected<Project> back = loadProject(path);
        load.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
        loadCpu.push_back(cpuMs() - cpu);
        f.ok = f.ok && back.ok() && back->keyframes.size() == project.keyframes.size();
    }
    std::error_code ec;
    f.megabytes = static_cast<double>(std::filesystem::file_size(path, ec)) / 1e6;
    std::filesystem::remove(path, ec);
    f.saveMs = median(save);
    f.loadMs = median(load);
    f.saveCpuMs = median(saveCpu);
    f.loadCpuMs = median(loadCpu);
    return f;
}

} // namespace

void printProjectFigures(const BenchOptions &options)
{
    const ProjectFigures f = measureProject(options.quick ? 1 : 3);
    nlohmann::ordered_json figures = {{"ok", f.ok},          {"load_ms", f.loadMs},         {"save_ms", f.saveMs},
                                      {"load_cpu_ms", f.loadCpuMs}, {"save_cpu_ms", f.saveCpuMs}, {"file_mb", f.megabytes}};
    std::cout << figures.dump() << '\n';
}

// Measured in another process (this program again, `bench --project-figures`) so that its peak
// resident memory is the project's alone.
void benchProject(const BenchOptions &options, nlohmann::ordered_json &out)
{
    std::vector<std::string> args{"bench", "--project-figures"};
    if (options.quick)
        args.push_back("--quick");
    const ChildJobResult child = runChildProgram(runningExecutable(), args, {.timeoutSeconds = 600});
    if (child.outcome != ChildOutcome::Finished)
        return; // the figures are missing from the output, which the bench test notices
    const auto f = nlohmann::json::parse(child.bytes, nullptr, false);
    if (!f.is_object() || !f.value("ok", false))
        return;
    out["project_load_ms_2000"] = f["load_ms"];
    out["project_save_ms_2000"] = f["save_ms"];
    out["project_load_cpu_ms_2000"] = f["load_cpu_ms"];
    out["project_save_cpu_ms_2000"] = f["save_cpu_ms"];
    out["peak_rss_mb_2000"] = child.peakMemoryMb;
    out["project_file_mb_2000"] = f["file_mb"];
}

} // namespace linea::cli
