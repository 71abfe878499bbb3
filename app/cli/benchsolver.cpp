// linea-cli bench, solver section: medians over generated strokes (docs/solver.md).
#include "cli/bench.h"

#include "character/character.h"
#include "solve/bodylinechoice.h"
#include "stroke/hermitefit.h"
#include "stroke/strokeprep.h"

#include <algorithm>
#include <chrono>
#include <random>
#include <string>
#include <vector>

namespace linea::cli {

namespace {

double median(std::vector<double> v)
{
    if (v.empty())
        return 0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

struct BenchCase {
    Stroke stroke;
    std::string line;
};

// A pose bent by view-plane rotations along a body line, and a noisy stroke through its projection.
BenchCase makeCase(const Character &ch, std::mt19937 &rng)
{
    std::uniform_real_distribution<double> angle(-0.25, 0.25), yaw(-0.7, 0.7), unit(0, 1);
    std::normal_distribution<double> noise(0, 1.0);
    const double a = yaw(rng);
    Camera cam;
    cam.eye = Vec3(4.2 * std::sin(a), 0.9 + 0.4 * unit(rng), 4.2 * std::cos(a));
    cam.target = Vec3(0, 0.9, 0);
    const Viewport vp{1280, 720};
    const BodyLine &line = ch.bodyLines[rng() % ch.bodyLines.size()];
    const Vec3 axis = viewingPlaneAxis(cam);
    Pose pose = Pose::rest(ch.skeleton);
    const auto rest = restWorldTransforms(ch.skeleton);
    const double bendA = angle(rng), bendB = angle(rng);
    for (size_t k = 0; k < line.joints.size(); ++k) {
        const int j = line.joints[k];
        const double t = double(k) / line.joints.size();
        pose.rotations[j] = Quat(Eigen::AngleAxisd(t < 0.5 ? bendA : bendB, rest[j].rotation.conjugate() * axis));
    }
    const auto world = worldPositions(ch.skeleton, pose);
    std::vector<Vec2> joints;
    for (int j : line.joints)
        joints.push_back(projectToPixels(cam, vp, world[j]));
    BenchCase c;
    for (size_t i = 0; i + 1 < joints.size(); ++i)
        for (int s = 0; s < 8; ++s)
            c.stroke.points.push_back(joints[i] + (joints[i + 1] - joints[i]) * (s / 8.0) + Vec2(noise(rng), noise(rng)));
    c.stroke.points.push_back(joints.back());
    if (rng() % 2)
        std::reverse(c.stroke.points.begin(), c.stroke.points.end());
    c.stroke.camera = cam;
    c.stroke.viewport = vp;
    c.line = line.id;
    return c;
}

template <typename F>
double timeMs(F &&f)
{
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace

void benchSolver(const BenchOptions &options, nlohmann::ordered_json &out)
{
    const Character ch = makeMannequin();
    std::mt19937 rng(20131113);
    std::vector<BenchCase> cases;
    for (int i = 0; i < options.cases; ++i)
        cases.push_back(makeCase(ch, rng));
    StrokeSolver solver;
    const Pose rest = Pose::rest(ch.skeleton);
    Pose pose;
    std::vector<double> fixedMs, autoMs, fitUs, iterations;
    int autoMatches = 0; // auto solves that chose the generating line (many are ambiguous in view)
    const int repeats = options.quick ? 1 : 3;
    for (BenchCase &c : cases) {
        const auto prepared = prepareStroke(c.stroke.points);
        if (!prepared)
            continue;
        double fitBest = 1e300;
        for (int r = 0; r < 20 * repeats; ++r)
            fitBest = std::min(fitBest, timeMs([&] { volatile double x = fitLoaCurve(prepared->samples).residualPx; (void)x; }));
        fitUs.push_back(fitBest * 1000);
        c.stroke.bodyLine = c.line;
        double best = 1e300;
        for (int r = 0; r < repeats; ++r)
            best = std::min(best, timeMs([&] {
                auto s = solver.solve(ch, c.stroke, rest, "", pose);
                if (s)
                    iterations.push_back(s->iterations);
            }));
        fixedMs.push_back(best);
        c.stroke.bodyLine = "auto";
        best = 1e300;
        for (int r = 0; r < repeats; ++r)
            best = std::min(best, timeMs([&] {
                auto s = solver.solve(ch, c.stroke, rest, "", pose);
                if (s && r == 0 && s->result.bodyLine == c.line)
                    ++autoMatches;
            }));
        autoMs.push_back(best);
    }
    out["solve_fixed_ms"] = median(fixedMs);
    out["solve_auto_ms"] = median(autoMs);
    out["fit_us"] = median(fitUs);
    out["iterations_median"] = median(iterations);
    out["cases"] = static_cast<int>(fixedMs.size());
    out["auto_generating_line_fraction"] = fixedMs.empty() ? 0.0 : double(autoMatches) / double(fixedMs.size());
}

} // namespace linea::cli
