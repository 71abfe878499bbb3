// Humanoid extremities by joint names of the common rig conventions (CMU/MotionBuilder, Mixamo,
// Biped, Blender, Unreal...), and the word splitting that mirroring reads names with too.
#include "skeleton/humanoidnames.h"

#include <algorithm>
#include <cctype>
#include <set>

namespace linea {

namespace {

enum class Part { None, Head, Hand, Foot, Root };
enum class Side { None, Left, Right };

/** What a joint name says: which part, which side, and how sure ("hand" beats "wrist"). */
struct NameMatch {
    Part part = Part::None;
    Side side = Side::None;
    int score = 0;
};

/** Splits "mixamorig:LeftHandIndex1" into {"left", "hand", "index", "1"}, lower case. */
std::vector<std::string> tokenize(std::string_view name)
{
    if (auto pos = name.find_last_of(":|"); pos != std::string_view::npos)
        name = name.substr(pos + 1); // namespaces ("mixamorig:") and FBX/Maya paths
    std::vector<std::string> tokens;
    for (const NameWord &w : nameWords(name)) {
        std::string token(name.substr(w.begin, w.end - w.begin));
        for (char &c : token)
            c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        tokens.push_back(std::move(token));
    }
    return tokens;
}

bool isNumber(const std::string &t)
{
    return std::all_of(t.begin(), t.end(), [](unsigned char c) { return std::isdigit(c); });
}

/** Drops digits, rig prefixes ("Bip01", "B_", "DEF-") and suffixes ("_jnt"). */
std::vector<std::string> coreTokens(std::vector<std::string> tokens)
{
    static const std::set<std::string> prefixes{"mixamorig", "bip", "b", "def", "sk", "jnt", "j", "bn"};
    static const std::set<std::string> suffixes{"jnt", "joint", "bone", "bn", "jj"};
    std::erase_if(tokens, isNumber);
    while (tokens.size() > 1 && prefixes.count(tokens.front()))
        tokens.erase(tokens.begin());
    while (tokens.size() > 1 && suffixes.count(tokens.back()))
        tokens.pop_back();
    return tokens;
}

Side sideOf(const std::string &t)
{
    if (t == "left" || t == "l" || t == "lf" || t == "lft")
        return Side::Left;
    if (t == "right" || t == "r" || t == "rt" || t == "rgt")
        return Side::Right;
    return Side::None;
}

/** The part a single word names; score 2 for the usual word, 1 for a synonym. */
std::pair<Part, int> partOf(const std::string &word)
{
    if (word == "head")
        return {Part::Head, 2};
    if (word == "hand")
        return {Part::Hand, 2};
    if (word == "wrist")
        return {Part::Hand, 1};
    if (word == "foot")
        return {Part::Foot, 2};
    if (word == "ankle")
        return {Part::Foot, 1};
    if (word == "hips" || word == "pelvis")
        return {Part::Root, 2};
    if (word == "hip")
        return {Part::Root, 1};
    return {Part::None, 0};
}

/** A part word with its side glued on: "lhand", "rightfoot". */
NameMatch gluedMatch(const std::string &word)
{
    for (const char *prefix : {"left", "right", "l", "r"}) {
        const std::string p = prefix;
        if (word.size() > p.size() && word.compare(0, p.size(), p) == 0) {
            const auto [part, score] = partOf(word.substr(p.size()));
            if (part == Part::Hand || part == Part::Foot)
                return {part, sideOf(p), score};
        }
    }
    return {};
}

NameMatch matchName(std::string_view name)
{
    std::vector<std::string> tokens = coreTokens(tokenize(name));
    Side side = Side::None;
    for (auto it = tokens.begin(); it != tokens.end();) {
        const Side s = tokens.size() > 1 ? sideOf(*it) : Side::None;
        if (s == Side::None) {
            ++it;
            continue;
        }
        if (side != Side::None)
            return {}; // "left ... right": not one side
        side = s;
        it = tokens.erase(it);
    }
    if (tokens.size() != 1)
        return {};
    if (side == Side::None) {
        if (NameMatch glued = gluedMatch(tokens[0]); glued.part != Part::None)
            return glued;
    }
    const auto [part, score] = partOf(tokens[0]);
    const bool sided = part == Part::Hand || part == Part::Foot;
    if (part == Part::None || sided != (side != Side::None))
        return {}; // a hand needs a side; a head or a pelvis must not have one
    return {part, side, score};
}

int depthOf(const Skeleton &skeleton, int joint)
{
    int d = 0;
    for (int j = joint; skeleton.parents[j] >= 0; j = skeleton.parents[j])
        ++d;
    return d;
}

/** Slot of a name match in the map: 0..4 extremities, kExtremityCount for the root, -1 none. */
int slotOf(const NameMatch &m)
{
    switch (m.part) {
    case Part::Head:
        return static_cast<int>(Extremity::Head);
    case Part::Hand:
        return static_cast<int>(m.side == Side::Left ? Extremity::LeftHand : Extremity::RightHand);
    case Part::Foot:
        return static_cast<int>(m.side == Side::Left ? Extremity::LeftFoot : Extremity::RightFoot);
    case Part::Root:
        return kExtremityCount;
    case Part::None:
        break;
    }
    return -1;
}

} // namespace

std::vector<NameWord> nameWords(std::string_view name)
{
    std::vector<NameWord> words;
    size_t start = std::string_view::npos;
    const auto flush = [&](size_t at) {
        if (start != std::string_view::npos && at > start)
            words.push_back({start, at});
        start = std::string_view::npos;
    };
    for (size_t i = 0; i < name.size(); ++i) {
        const unsigned char c = name[i];
        if (!std::isalnum(c)) {
            flush(i);
            continue;
        }
        if (start != std::string_view::npos) {
            const unsigned char prev = name[i - 1];
            const bool nextLower =
                i + 1 < name.size() && std::islower(static_cast<unsigned char>(name[i + 1]));
            const bool camel = std::isupper(c) && (std::islower(prev) || (std::isupper(prev) && nextLower));
            if (camel || bool(std::isdigit(c)) != bool(std::isdigit(prev)))
                flush(i);
        }
        if (start == std::string_view::npos)
            start = i;
    }
    flush(name.size());
    return words;
}

// Best score wins, then depth.
HumanoidMap humanoidMapFromNames(const Skeleton &skeleton)
{
    std::array<int, kExtremityCount + 1> best;
    std::array<std::pair<int, int>, kExtremityCount + 1> rank; // (score, -depth)
    best.fill(-1);
    for (int j = 0; j < skeleton.size(); ++j) {
        const NameMatch m = matchName(skeleton.names[j]);
        const int slot = slotOf(m);
        if (slot < 0)
            continue;
        const std::pair<int, int> r{m.score, -depthOf(skeleton, j)};
        if (best[slot] < 0 || r > rank[slot]) {
            best[slot] = j;
            rank[slot] = r;
        }
    }
    HumanoidMap map;
    std::copy_n(best.begin(), kExtremityCount, map.extremities.begin());
    map.root = best[kExtremityCount];
    return map;
}

} // namespace linea
