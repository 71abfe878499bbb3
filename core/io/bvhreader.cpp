#include "io/bvhreader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace linea {

namespace {

/** One channel: a translation or a rotation (degrees) along or about axis 0, 1 or 2. */
struct Channel {
    bool rotation = false;
    int axis = 0;
};

struct JointChannels {
    int joint = -1;
    std::vector<Channel> channels;
};

/** Whitespace-separated tokens with line numbers. */
class Lexer
{
public:
    explicit Lexer(std::string_view text) : mText(text) {}

    /** Bytes not read yet: a bound on how many numbers can still follow. */
    size_t remaining() const { return mText.size() - mPos; }

    /** Next token, or empty at the end of the text. */
    std::string_view next()
    {
        skipSpace();
        const size_t start = mPos;
        while (mPos < mText.size() && !isSpace(mText[mPos]))
            ++mPos;
        // At the end of the text, errors point at the last line that has anything on it.
        if (start < mPos)
            mTokenLine = mLine;
        return mText.substr(start, mPos - start);
    }
    /** The rest of the current line, trimmed (joint names may contain spaces). */
    std::string_view restOfLine()
    {
        while (mPos < mText.size() && (mText[mPos] == ' ' || mText[mPos] == '\t'))
            ++mPos;
        const size_t start = mPos;
        while (mPos < mText.size() && mText[mPos] != '\n' && mText[mPos] != '\r')
            ++mPos;
        size_t end = mPos;
        while (end > start && isSpace(mText[end - 1]))
            --end;
        mTokenLine = mLine;
        return mText.substr(start, end - start);
    }
    int line() const { return mTokenLine; }

private:
    static bool isSpace(char c)
    {
        return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
    }
    void skipSpace()
    {
        while (mPos < mText.size() && isSpace(mText[mPos])) {
            if (mText[mPos] == '\n')
                ++mLine;
            ++mPos;
        }
    }

    std::string_view mText;
    size_t mPos = 0;
    int mLine = 1;
    int mTokenLine = 1;
};

bool parseDouble(std::string_view token, double &value)
{
    if (!token.empty() && token.front() == '+')
        token.remove_prefix(1);
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    return ec == std::errc() && ptr == token.data() + token.size() && std::isfinite(value);
}

class Parser
{
public:
    explicit Parser(std::string_view text) : mLex(text) {}
    Expected<BvhClip> parse();

private:
    Error error(const std::string &message) const
    {
        return makeError("BVH line " + std::to_string(mLex.line()) + ": " + message);
    }
    Status expect(std::string_view wanted);
    Status readOffset(Vec3 &offset);
    Status readJoint(int parent, const std::string &name, int depth = 0);
    Status readEndSite(int parent);
    Status readMotion();
    Quat rotationOf(const JointChannels &jc, const double *values, Vec3 *position) const;

    Lexer mLex;
    BvhClip mClip;
    std::vector<JointChannels> mChannels; ///< in file order
    int mChannelCount = 0;
};

Status Parser::expect(std::string_view wanted)
{
    const std::string_view token = mLex.next();
    if (token != wanted)
        return error("expected '" + std::string(wanted) + "' but found '" +
                     (token.empty() ? std::string("end of file") : std::string(token)) + "'");
    return {};
}

Status Parser::readOffset(Vec3 &offset)
{
    if (Status s = expect("OFFSET"); !s)
        return s;
    for (int i = 0; i < 3; ++i) {
        const std::string_view token = mLex.next();
        if (!parseDouble(token, offset[i]))
            return error("expected a number in OFFSET but found '" + std::string(token) + "'");
    }
    return {};
}

Status Parser::readEndSite(int parent)
{
    if (Status s = expect("Site"); !s)
        return s;
    if (Status s = expect("{"); !s)
        return s;
    Vec3 offset;
    if (Status s = readOffset(offset); !s)
        return s;
    if (Status s = expect("}"); !s)
        return s;
    mClip.skeleton.addJoint(kBvhEndSitePrefix + mClip.skeleton.names[parent], parent, offset);
    mClip.endSite.push_back(true);
    return {};
}

Status Parser::readJoint(int parent, const std::string &name, int depth)
{
    if (name.empty())
        return error("a joint needs a name");
    // Checked while reading: this recursion once overflowed the stack on 100,000 nested joints.
    if (depth > kMaxJointDepth)
        return error("joints nested more than " + std::to_string(kMaxJointDepth) +
                     " deep; Linea poses chains of up to that");
    if (mClip.skeleton.size() >= kMaxJoints)
        return error("more than " + std::to_string(kMaxJoints) + " joints; Linea poses rigs of up to that");
    if (Status s = expect("{"); !s)
        return s;
    Vec3 offset;
    if (Status s = readOffset(offset); !s)
        return s;
    const int joint = mClip.skeleton.addJoint(name, parent, offset);
    mClip.endSite.push_back(false);
    JointChannels jc{joint, {}};
    if (Status s = expect("CHANNELS"); !s)
        return s;
    double count = 0;
    if (!parseDouble(mLex.next(), count) || count < 0 || count > 6 || count != std::floor(count))
        return error("CHANNELS needs a count from 0 to 6");
    static const std::pair<std::string_view, Channel> kNames[] = {
        {"Xposition", {false, 0}}, {"Yposition", {false, 1}}, {"Zposition", {false, 2}},
        {"Xrotation", {true, 0}},  {"Yrotation", {true, 1}},  {"Zrotation", {true, 2}}};
    for (int i = 0; i < static_cast<int>(count); ++i) {
        const std::string_view token = mLex.next();
        bool known = false;
        for (const auto &[id, channel] : kNames)
            if (token == id) {
                jc.channels.push_back(channel);
                known = true;
            }
        if (!known)
            return error("unknown channel '" + std::string(token) + "'");
    }
    if (parent >= 0)
        for (Channel c : jc.channels)
            if (!c.rotation) {
                mClip.warnings.push_back("joint " + name + " has position channels; they are ignored");
                break;
            }
    mChannelCount += static_cast<int>(jc.channels.size());
    mChannels.push_back(std::move(jc));
    for (;;) {
        const std::string_view token = mLex.next();
        if (token == "}")
            return {};
        if (token == "JOINT") {
            const std::string child(mLex.restOfLine());
            if (Status s = readJoint(joint, child, depth + 1); !s)
                return s;
        } else if (token == "End") {
            if (Status s = readEndSite(joint); !s)
                return s;
        } else {
            return error("expected JOINT, End Site or '}' in joint " + name + " but found '" +
                         (token.empty() ? std::string("end of file") : std::string(token)) + "'");
        }
    }
}

Quat Parser::rotationOf(const JointChannels &jc, const double *values, Vec3 *position) const
{
    constexpr double kDeg = M_PI / 180.0;
    Quat q = Quat::Identity();
    for (size_t i = 0; i < jc.channels.size(); ++i) {
        const Channel c = jc.channels[i];
        if (c.rotation)
            q = q * Quat(Eigen::AngleAxisd(values[i] * kDeg, Vec3::Unit(c.axis)));
        else if (position)
            (*position)[c.axis] = values[i];
    }
    return q.normalized();
}

Status Parser::readMotion()
{
    if (Status s = expect("MOTION"); !s)
        return s;
    if (Status s = expect("Frames:"); !s)
        return s;
    double frames = 0;
    if (!parseDouble(mLex.next(), frames) || frames < 0 || frames != std::floor(frames) || frames > 1e8)
        return error("Frames: needs a whole number of frames");
    if (Status s = expect("Frame"); !s)
        return s;
    if (Status s = expect("Time:"); !s)
        return s;
    if (!parseDouble(mLex.next(), mClip.frameTime) || mClip.frameTime <= 0)
        return error("Frame Time: needs a positive number of seconds");
    const int frameCount = static_cast<int>(frames);
    std::vector<double> values(mChannelCount);
    // Reserve no more frames than the text can hold (a number and a space each channel): a
    // corrupt "Frames: 66366212" on a short file asked for 3 GB here (found by fuzz_bvh).
    const size_t fit = mLex.remaining() / (2 * static_cast<size_t>(std::max(mChannelCount, 1))) + 1;
    mClip.frames.reserve(std::min(static_cast<size_t>(frameCount), fit));
    for (int f = 0; f < frameCount; ++f) {
        for (int c = 0; c < mChannelCount; ++c) {
            const std::string_view token = mLex.next();
            if (token.empty())
                return error("the file ends in frame " + std::to_string(f) + " of " +
                             std::to_string(frameCount) + " (Frames: says " + std::to_string(frameCount) +
                             ")");
            if (!parseDouble(token, values[c]))
                return error("expected a number in frame " + std::to_string(f) + " but found '" +
                             std::string(token) + "'");
        }
        Pose pose = Pose::rest(mClip.skeleton);
        const double *v = values.data();
        for (const JointChannels &jc : mChannels) {
            Vec3 *position = jc.joint == 0 ? &pose.root : nullptr;
            pose.rotations[jc.joint] = rotationOf(jc, v, position);
            v += jc.channels.size();
        }
        mClip.frames.push_back(std::move(pose));
    }
    // Whole frames of numbers past the count (Boxing_Toes.bvh of assimp-testmodels has one) are
    // ignored as three.js and Assimp ignore them, with a warning; anything else is an error.
    size_t surplus = 0;
    for (std::string_view extra = mLex.next(); !extra.empty(); extra = mLex.next(), ++surplus) {
        double ignored = 0;
        if (!parseDouble(extra, ignored))
            return error("unexpected '" + std::string(extra) + "' after the " + std::to_string(frameCount) +
                         " frames that Frames: announces");
    }
    if (surplus % static_cast<size_t>(std::max(mChannelCount, 1)) != 0)
        return error("the data after the " + std::to_string(frameCount) + " frames that Frames: announces is " +
                     std::to_string(surplus) + " numbers, not whole frames of " + std::to_string(mChannelCount));
    if (surplus > 0)
        mClip.warnings.push_back(std::to_string(surplus / std::max(mChannelCount, 1)) +
                                 " frame(s) of data past the " + std::to_string(frameCount) +
                                 " that Frames: announces were ignored");
    return {};
}

Expected<BvhClip> Parser::parse()
{
    if (Status s = expect("HIERARCHY"); !s)
        return s.error();
    if (Status s = expect("ROOT"); !s)
        return s.error();
    const std::string rootName(mLex.restOfLine());
    if (Status s = readJoint(-1, rootName); !s)
        return s.error();
    // Further ROOTs (rare) become extra roots of the skeleton; they follow joint 0's translation.
    for (;;) {
        Lexer peek = mLex;
        if (peek.next() != "ROOT")
            break;
        mLex.next();
        const std::string name(mLex.restOfLine());
        mClip.warnings.push_back("second root " + name + " follows the first root's translation");
        if (Status s = readJoint(-1, name); !s)
            return s.error();
    }
    if (Status s = readMotion(); !s)
        return s.error();
    if (Status s = mClip.skeleton.validate(); !s)
        return makeError("BVH hierarchy: " + s.message());
    return std::move(mClip);
}

} // namespace

Expected<BvhClip> parseBvh(std::string_view text)
{
    return Parser(text).parse();
}

Expected<BvhClip> readBvh(const std::filesystem::path &path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return makeError("cannot open " + path.string() + " for reading");
    std::stringstream buffer;
    buffer << in.rdbuf();
    auto clip = parseBvh(buffer.str());
    if (!clip)
        return makeError(path.filename().string() + ": " + clip.message());
    return clip;
}

} // namespace linea
