// linea-cli bench, animation section: pose sampling and BVH / FBX export speed (medians).
#include "cli/bench.h"

#include "anim/contacts.h"
#include "anim/footlock.h"
#include "anim/sampler.h"
#include "character/character.h"
#include "io/bvhwriter.h"
#include "io/fbxwriter.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <random>
#include <unistd.h>

namespace linea::cli {

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/** Four smooth mannequin keyframes over `length` frames, with arms, legs and spine posed. */
AnimationTrack benchTrack(const Skeleton &skeleton, double length)
{
    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> u(-1, 1);
    AnimationTrack track;
    for (int k = 0; k < 4; ++k) {
        SequenceKey key;
        key.frame = length * k / 3.0;
        key.pose = Pose::rest(skeleton);
        key.pose.root += Vec3(u(rng), 0.1 * u(rng), u(rng));
        for (Quat &q : key.pose.rotations)
            q = Quat(Eigen::AngleAxisd(1.2 * u(rng), Vec3(u(rng), u(rng), u(rng)).normalized()));
        track.keys.push_back(std::move(key));
    }
    return track;
}

double elapsedMs(Clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/**
 * Four smooth mannequin keys over 48 frames standing on planted feet: the hips move and turn, the
 * spine and arms bend, the legs are put back on the rest footprints; both feet lock in all three
 * segments.
 */
Expected<BakedSequence> lockedSequence(const Character &character)
{
    const Skeleton &skeleton = character.skeleton;
    const Pose rest = Pose::rest(skeleton);
    const auto restWorld = worldTransforms(skeleton, rest);
    std::mt19937 rng(2025);
    std::uniform_real_distribution<double> u(-1, 1);
    AnimationTrack track;
    std::vector<std::vector<JointPin>> contacts;
    for (int k = 0; k < 4; ++k) {
        SequenceKey key;
        key.frame = 16.0 * k;
        key.pose = rest;
        if (k > 0) {
            key.pose.root += Vec3(0.1 * u(rng), -0.05 - 0.05 * std::abs(u(rng)), 0.1 * u(rng));
            for (const char *name : {"Hips", "Spine", "Spine1", "Neck", "LeftArm", "RightArm", "LeftForeArm"})
                if (const int j = skeleton.find(name); j >= 0)
                    key.pose.rotations[j] = Quat(Eigen::AngleAxisd(0.4 * u(rng), Vec3(u(rng), u(rng), u(rng)).normalized()));
            for (const Limb &limb : humanoidLimbs(character))
                if (limb.extremity == Extremity::LeftFoot || limb.extremity == Extremity::RightFoot)
                    plantLimb(skeleton, limb, restWorld[limb.end], key.pose);
        }
        contacts.push_back(plantedContacts(character, key.pose, kContactTolerance));
        track.keys.push_back(std::move(key));
    }
    auto baked = BakedSequence::bake(skeleton, track);
    if (baked)
        baked->setLimbLocks(skeleton, findLimbLocks(character, track.keys, contacts));
    return baked;
}

/** Median microseconds of one SamplingJob::run() at a random time of the sequence. */
double sampleMicroseconds(const BakedSequence &sequence, const Skeleton &skeleton, double length, int samples)
{
    Pose pose = Pose::rest(skeleton);
    SamplingJob job{&sequence, 0.0, &pose};
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> time(0, length);
    std::vector<double> us;
    us.reserve(samples);
    for (int i = 0; i < samples; ++i) {
        job.frame = time(rng);
        const auto start = Clock::now();
        job.run();
        us.push_back(elapsedMs(start) * 1000.0);
    }
    return median(us);
}

/** fbx_export_ms_10k: sample 10,000 frames and write them, with the skinned mesh, as binary FBX. */
void benchFbxExport(const Character &character, const BvhFrameSource &source, int frames, int runs,
                    nlohmann::ordered_json &out)
{
    const auto path =
        std::filesystem::temp_directory_path() / ("linea_bench_" + std::to_string(::getpid()) + ".fbx");
    std::vector<Pose> poses(frames, Pose::rest(character.skeleton));
    std::vector<double> ms;
    for (int r = 0; r < runs; ++r) {
        const auto start = Clock::now();
        for (int i = 0; i < frames; ++i)
            source(i, poses[i]);
        const Status status = writeFbx({&character, poses, 24}, path);
        ms.push_back(elapsedMs(start));
        if (!status)
            break;
    }
    std::error_code ec;
    out["fbx_export_bytes_10k"] = std::filesystem::file_size(path, ec);
    std::filesystem::remove(path, ec);
    out["fbx_export_ms_10k"] = median(ms);
}

} // namespace

void benchAnimation(const BenchOptions &options, nlohmann::ordered_json &out)
{
    const Character mannequin = makeMannequin();
    const Skeleton &skeleton = mannequin.skeleton;

    // sample_us: one SamplingJob::run() at a random time of a 48-frame, 4-key smooth sequence.
    auto sequence = BakedSequence::bake(skeleton, benchTrack(skeleton, 47));
    if (!sequence)
        return;
    const int samples = std::max(1000, options.cases * 10);
    out["sample_us"] = sampleMicroseconds(*sequence, skeleton, 47, samples);
    out["sample_joints"] = skeleton.size();
    // sample_lock_us: the same with both feet locked between every pair of keys (issue 13: <= 20).
    if (auto locked = lockedSequence(mannequin); locked) {
        out["sample_lock_us"] = sampleMicroseconds(*locked, skeleton, 48, samples);
        out["sample_lock_limbs"] = locked->limbLocks().size();
    }

    // bvh_export_ms_10k: sample and write 10,000 frames of the mannequin to a temporary file.
    const int frames = 10000;
    auto longSequence = BakedSequence::bake(skeleton, benchTrack(skeleton, frames - 1));
    if (!longSequence)
        return;
    SamplingJob exportJob{&*longSequence, 0.0, nullptr};
    const auto source = [&](int i, Pose &p) {
        exportJob.frame = i;
        exportJob.output = &p;
        exportJob.run();
    };
    const auto path =
        std::filesystem::temp_directory_path() / ("linea_bench_" + std::to_string(::getpid()) + ".bvh");
    std::vector<double> ms;
    const int runs = options.quick ? 1 : 5;
    for (int r = 0; r < runs; ++r) {
        BvhWriteOptions writeOptions;
        writeOptions.fps = 24;
        const auto start = Clock::now();
        const Status status = writeBvhFile(path, skeleton, frames, source, writeOptions);
        ms.push_back(elapsedMs(start));
        if (!status)
            break;
    }
    std::error_code ec;
    out["bvh_export_bytes_10k"] = std::filesystem::file_size(path, ec);
    std::filesystem::remove(path, ec);
    out["bvh_export_ms_10k"] = median(ms);
    benchFbxExport(mannequin, source, frames, runs, out);
}

} // namespace linea::cli
