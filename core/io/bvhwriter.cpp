#include "io/bvhwriter.h"

#include "io/atomicfile.h"
#include "io/euler.h"

#include <algorithm>
#include <charconv>
#include <cctype>
#include <cmath>
#include <set>

namespace linea {

namespace {

/**
 * Appends value with exactly `decimals` digits after the point (no exponent, which some BVH
 * readers reject). Scales to an integer and prints that: several times faster than
 * std::to_chars(fixed), and within half a unit of the last digit like it.
 */
void appendFixed(std::string &out, double value, int decimals)
{
    static constexpr double kScale[] = {1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12};
    char buffer[64];
    const double scaled = decimals <= 12 ? std::abs(value) * kScale[decimals] : 1e300;
    if (scaled < 9e15) {
        const long long units = std::llround(scaled);
        char *p = buffer;
        if (value < 0 && units != 0) // a value that rounds to zero is "0.000", not "-0.000"
            *p++ = '-';
        char digits[24];
        const auto r = std::to_chars(digits, digits + sizeof digits, units);
        const int count = static_cast<int>(r.ptr - digits);
        const int whole = count - decimals;
        if (whole <= 0) {
            *p++ = '0';
            *p++ = '.';
            for (int i = whole; i < 0; ++i)
                *p++ = '0';
            p = std::copy(digits, r.ptr, p);
        } else {
            p = std::copy(digits, digits + whole, p);
            if (decimals > 0) {
                *p++ = '.';
                p = std::copy(digits + whole, r.ptr, p);
            }
        }
        out.append(buffer, p);
        return;
    }
    const auto result =
        std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
    out.append(buffer, result.ptr);
}

constexpr int kPositionDecimals = 8; // well below 1e-6 of any rig's height in its units
constexpr int kAngleDecimals = 6;    // 1e-6 degree

void appendIndent(std::string &out, int depth)
{
    out.append(static_cast<size_t>(depth), '\t');
}

void appendVec(std::string &out, const Vec3 &v)
{
    for (int i = 0; i < 3; ++i) {
        out += ' ';
        appendFixed(out, v[i], kPositionDecimals);
    }
}

struct Layout {
    std::vector<std::string> names;
    std::vector<bool> endSite;
    std::vector<std::vector<int>> children;
    std::vector<int> channelJoints; ///< joints with channels, in file (depth-first) order
    std::vector<Vec3> offsets;      ///< per joint, in the parent's world-aligned frame
};

void writeJoint(std::string &out, const Layout &layout, int joint, int depth)
{
    appendIndent(out, depth);
    out += depth == 0 ? "ROOT " : "JOINT ";
    out += layout.names[joint];
    out += '\n';
    appendIndent(out, depth);
    out += "{\n";
    appendIndent(out, depth + 1);
    out += "OFFSET";
    appendVec(out, layout.offsets[joint]);
    out += '\n';
    appendIndent(out, depth + 1);
    out += depth == 0 ? "CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
                      : "CHANNELS 3 Zrotation Yrotation Xrotation\n";
    bool wroteEnd = false;
    for (int child : layout.children[joint]) {
        if (layout.endSite[child]) {
            appendIndent(out, depth + 1);
            out += "End Site\n";
            appendIndent(out, depth + 1);
            out += "{\n";
            appendIndent(out, depth + 2);
            out += "OFFSET";
            appendVec(out, layout.offsets[child]);
            out += '\n';
            appendIndent(out, depth + 1);
            out += "}\n";
            wroteEnd = true;
        } else {
            writeJoint(out, layout, child, depth + 1);
        }
    }
    if (layout.children[joint].empty() && !wroteEnd) {
        // A leaf written as a joint (its parent has other children): BVH wants an End Site; a
        // stub as long as the joint's own offset gives importers a bone to show.
        appendIndent(out, depth + 1);
        out += "End Site\n";
        appendIndent(out, depth + 1);
        out += "{\n";
        appendIndent(out, depth + 2);
        out += "OFFSET";
        appendVec(out, depth == 0 ? Vec3(0, 0, 0) : layout.offsets[joint]);
        out += '\n';
        appendIndent(out, depth + 1);
        out += "}\n";
    }
    appendIndent(out, depth);
    out += "}\n";
}

void collectChannelJoints(const Layout &layout, int joint, std::vector<int> &order)
{
    order.push_back(joint);
    for (int child : layout.children[joint])
        if (!layout.endSite[child])
            collectChannelJoints(layout, child, order);
}

void appendFrameTime(std::string &out, double fps)
{
    const double frameTime = 1.0 / fps;
    // At least 9 significant digits: 1/24 -> 0.0416666667.
    const int decimals = std::max(1, 8 - static_cast<int>(std::floor(std::log10(frameTime))));
    appendFixed(out, frameTime, decimals);
}

} // namespace

std::vector<std::string> bvhJointNames(const Skeleton &skeleton)
{
    std::vector<std::string> names;
    std::set<std::string> used;
    for (const std::string &original : skeleton.names) {
        std::string name;
        for (unsigned char c : original) {
            if (c >= 0x80 && c < 0xc0) // a UTF-8 continuation byte: its character is already a '_'
                continue;
            name += std::isalnum(c) && c < 0x80 ? static_cast<char>(c) : '_';
        }
        if (name.empty())
            name = "joint";
        if (std::isdigit(static_cast<unsigned char>(name[0])))
            name.insert(name.begin(), '_');
        std::string unique = name;
        for (int k = 2; used.count(unique); ++k)
            unique = name + "_" + std::to_string(k);
        used.insert(unique);
        names.push_back(unique);
    }
    return names;
}

std::vector<bool> bvhEndSites(const Skeleton &skeleton)
{
    const auto children = skeleton.children();
    std::vector<bool> endSite(skeleton.names.size(), false);
    for (int j = 1; j < skeleton.size(); ++j) {
        const int p = skeleton.parents[j];
        endSite[j] = p >= 0 && children[j].empty() && children[p].size() == 1;
    }
    return endSite;
}

namespace {

Status checkWritable(const Skeleton &skeleton, int frameCount, const BvhWriteOptions &options)
{
    if (Status s = skeleton.validate(); !s)
        return makeError("cannot write BVH: " + s.message());
    for (int j = 1; j < skeleton.size(); ++j)
        if (skeleton.parents[j] < 0)
            return makeError("BVH has a single root, but joint " + skeleton.names[j] +
                             " is a second root of this rig; parent it under " + skeleton.names[0]);
    if (frameCount < 1)
        return makeError("cannot write BVH: there are no frames to export");
    if (!std::isfinite(options.fps) || options.fps <= 0)
        return makeError("cannot write BVH: fps must be a positive number");
    return {};
}

Layout makeLayout(const Skeleton &skeleton, const std::vector<RigidTransform> &rest)
{
    Layout layout{bvhJointNames(skeleton), bvhEndSites(skeleton), skeleton.children(), {}, {}};
    layout.offsets.resize(skeleton.size());
    layout.offsets[0] = Vec3::Zero(); // the root's world position is all in its position channels
    for (int j = 1; j < skeleton.size(); ++j)
        layout.offsets[j] = rest[skeleton.parents[j]].rotation * skeleton.restTranslations[j];
    collectChannelJoints(layout, 0, layout.channelJoints);
    return layout;
}

/**
 * Per frame: the file's world rotation of joint j is ours with the rest rotation taken out,
 * F(j) = W(j) · Wrest(j)^-1; its channels hold F(parent)^-1 · F(j). Buffers are sized once.
 */
class FrameWriter
{
public:
    FrameWriter(const Skeleton &skeleton, const Layout &layout, const std::vector<RigidTransform> &rest)
        : mSkeleton(skeleton), mLayout(layout), mPose(Pose::rest(skeleton)), mWorld(skeleton.size()),
          mFileWorld(skeleton.size()), mPrevious(skeleton.size(), Vec3::Zero()), mRestInverse(skeleton.size())
    {
        for (int j = 0; j < skeleton.size(); ++j)
            mRestInverse[j] = rest[j].rotation.conjugate();
    }

    void append(std::string &out, const BvhFrameSource &frames, int f)
    {
        frames(f, mPose);
        computeWorldTransforms(mSkeleton, mPose, mWorld);
        for (int j = 0; j < mSkeleton.size(); ++j)
            mFileWorld[j] = mWorld[j].rotation * mRestInverse[j];
        appendFixed(out, mWorld[0].translation.x(), kPositionDecimals);
        for (int i = 1; i < 3; ++i) {
            out += ' ';
            appendFixed(out, mWorld[0].translation[i], kPositionDecimals);
        }
        for (int j : mLayout.channelJoints) {
            const int p = mSkeleton.parents[j];
            const Quat local = p < 0 ? mFileWorld[j] : mFileWorld[p].conjugate() * mFileWorld[j];
            mPrevious[j] = eulerXYZDegrees(local, mPrevious[j]);
            for (int i = 2; i >= 0; --i) { // Zrotation Yrotation Xrotation
                out += ' ';
                appendFixed(out, mPrevious[j][i], kAngleDecimals);
            }
        }
        // mayaImporterBVH reads all but the last space-separated field of a line (it expects
        // the newline there): a trailing space keeps the last joint's Xrotation.
        out += " \n";
    }

private:
    const Skeleton &mSkeleton;
    const Layout &mLayout;
    Pose mPose;
    std::vector<RigidTransform> mWorld;
    std::vector<Quat> mFileWorld;
    std::vector<Vec3> mPrevious; ///< last frame's Euler angles (x, y, z degrees), for continuity
    std::vector<Quat> mRestInverse;
};

} // namespace

Expected<std::string> writeBvhString(const Skeleton &skeleton, int frameCount, const BvhFrameSource &frames,
                                     const BvhWriteOptions &options)
{
    if (Status s = checkWritable(skeleton, frameCount, options); !s)
        return s.error();
    const std::vector<RigidTransform> rest = restWorldTransforms(skeleton);
    const Layout layout = makeLayout(skeleton, rest);
    std::string out;
    out.reserve(4096 + static_cast<size_t>(frameCount) * (layout.channelJoints.size() * 3 * 12 + 40));
    out += "HIERARCHY\n";
    writeJoint(out, layout, 0, 0);
    out += "MOTION\nFrames: ";
    out += std::to_string(frameCount);
    out += "\nFrame Time: ";
    appendFrameTime(out, options.fps);
    out += '\n';
    FrameWriter writer(skeleton, layout, rest);
    for (int f = 0; f < frameCount; ++f) {
        writer.append(out, frames, f);
        const bool report = (f + 1) % 500 == 0 || f + 1 == frameCount;
        if (report && options.progress && !options.progress(f + 1, frameCount))
            return makeError("export cancelled");
    }
    return out;
}

Expected<std::string> writeBvhString(const Skeleton &skeleton, std::span<const Pose> frames,
                                     const BvhWriteOptions &options)
{
    for (size_t f = 0; f < frames.size(); ++f)
        if (frames[f].rotations.size() != skeleton.names.size())
            return makeError("cannot write BVH: frame " + std::to_string(f) + " has " +
                             std::to_string(frames[f].rotations.size()) + " rotations for " +
                             std::to_string(skeleton.size()) + " joints");
    return writeBvhString(
        skeleton, static_cast<int>(frames.size()), [&](int i, Pose &out) { out = frames[i]; }, options);
}

Status writeBvhFile(const std::filesystem::path &path, const Skeleton &skeleton, int frameCount,
                    const BvhFrameSource &frames, const BvhWriteOptions &options)
{
    auto text = writeBvhString(skeleton, frameCount, frames, options);
    if (!text)
        return text.error();
    return writeFileAtomically(path, *text);
}

} // namespace linea
