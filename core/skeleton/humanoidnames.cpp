// Humanoid extremities by joint names of the common rig conventions (CMU/MotionBuilder, Mixamo,
// Biped, Blender, Unreal...), and the word splitting that mirroring reads names with too.
#include "skeleton/humanoidnames.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <tuple>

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

/** A rig's layers as Rigify writes them: deform bones first, then the original chain, then the rest. */
enum Layer { kExcluded = 0, kPlain = 1, kOriginal = 2, kDeform = 3 };

std::string lower(std::string_view text)
{
    std::string out(text);
    for (char &c : out)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

std::string_view withoutNamespace(std::string_view name)
{
    if (auto pos = name.find_last_of(":|"); pos != std::string_view::npos)
        name = name.substr(pos + 1); // namespaces ("mixamorig:") and FBX/Maya paths
    return name;
}

/** Splits "mixamorig:LeftHandIndex1" into {"left", "hand", "index", "1"}, lower case. */
std::vector<std::string> tokenize(std::string_view name)
{
    name = withoutNamespace(name);
    std::vector<std::string> tokens;
    for (const NameWord &w : nameWords(name))
        tokens.push_back(lower(name.substr(w.begin, w.end - w.begin)));
    return tokens;
}

/** DEF- (deform) > ORG- (original) > plain; MCH- (mechanism) bones are never extremities. */
Layer layerOf(const std::vector<std::string> &tokens)
{
    if (tokens.empty())
        return kPlain;
    if (tokens.front() == "def")
        return kDeform;
    if (tokens.front() == "org")
        return kOriginal;
    if (tokens.front() == "mch")
        return kExcluded;
    return kPlain;
}

bool isNumber(const std::string &t)
{
    return std::all_of(t.begin(), t.end(), [](unsigned char c) { return std::isdigit(c); });
}

/** Words that make a joint a helper, a control or a secondary, never a body part itself. */
bool isHelperWord(const std::string &t)
{
    static const std::set<std::string> helpers{"twist", "roll", "end", "nub", "tip", "top", "ik", "fk",
                                               "ctrl", "ctl", "control", "pole", "target", "tweak", "helper",
                                               "sec", "adj", "mch", "socket", "ref", "aux", "offset"};
    return helpers.count(t) > 0;
}

/**
 * Drops digits, rig prefixes ("Bip01", "B_", "DEF-", "CC_Base_", "J_Bip_C_") and suffixes ("_jnt"),
 * after the words every joint of the rig starts with (`common`: CAT's "Base Human").
 */
std::vector<std::string> coreTokens(std::vector<std::string> tokens, const std::vector<std::string> &common)
{
    static const std::set<std::string> prefixes{"mixamorig", "bip", "b", "def", "org", "sk",  "jnt",
                                                "j",         "bn",  "cc", "base", "c", "center", "mid"};
    static const std::set<std::string> suffixes{"jnt", "joint", "bone", "bn", "jj"};
    std::erase_if(tokens, isNumber);
    for (const std::string &word : common)
        if (tokens.size() > 1 && tokens.front() == word)
            tokens.erase(tokens.begin());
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

/** The part a single word names; score 2 for the usual word, 1 for a synonym, 0 for "root". */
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
    if (word == "root")
        return {Part::Root, 0}; // MakeHuman's hips; elsewhere often a joint on the floor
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

/** CAT names a limb's segments after the limb: "LArmPalm" is the hand, "LLegAnkle" the foot. */
NameMatch catMatch(const std::vector<std::string> &tokens, Side side)
{
    if (tokens.size() == 2 && tokens[0] == "arm" && tokens[1] == "palm")
        return {Part::Hand, side, 1};
    if (tokens.size() == 2 && tokens[0] == "leg" && tokens[1] == "ankle")
        return {Part::Foot, side, 1};
    return {};
}

NameMatch matchName(std::string_view name, const std::vector<std::string> &common)
{
    const std::vector<std::string> all = tokenize(name);
    if (std::any_of(all.begin(), all.end(), isHelperWord))
        return {}; // "upperarm_twist_01_l", "Bip01 L Finger0Nub", "hand_ik.L", "J_Sec_Hair1"
    std::vector<std::string> tokens = coreTokens(all, common);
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
    if (side != Side::None)
        if (NameMatch cat = catMatch(tokens, side); cat.part != Part::None)
            return cat;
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

/**
 * Rigify's spine: "spine" is the pelvis, "spine.001" ... "spine.006" go up to the head, with a
 * layer prefix ("DEF-spine.006"). 0 for "spine", n for "spine.00n", -1 for any other name.
 */
int rigifySpineIndex(std::string_view name)
{
    std::string n = lower(withoutNamespace(name));
    for (const char *prefix : {"def-", "org-", "def_", "org_"})
        if (n.rfind(prefix, 0) == 0)
            n = n.substr(4);
    if (n == "spine")
        return 0;
    if (n.size() == 9 && n.rfind("spine.", 0) == 0 && isNumber(n.substr(6)))
        return std::stoi(n.substr(6));
    return -1;
}

/** Words that at least 80 % of the joints start with, in order (CAT's "Base", "Human"). */
std::vector<std::string> commonLeadingWords(const Skeleton &skeleton)
{
    std::vector<std::vector<std::string>> all;
    for (const std::string &name : skeleton.names)
        all.push_back(tokenize(name));
    std::vector<std::string> common;
    for (size_t i = 0; i < 3; ++i) {
        std::map<std::string, int> counts;
        for (const auto &tokens : all)
            if (tokens.size() > i + 1)
                ++counts[tokens[i]];
        const auto best = std::max_element(counts.begin(), counts.end(),
                                           [](const auto &a, const auto &b) { return a.second < b.second; });
        if (best == counts.end() || best->second < 0.8 * skeleton.size() || sideOf(best->first) != Side::None ||
            partOf(best->first).first != Part::None)
            break;
        common.push_back(best->first);
        for (auto &tokens : all)
            if (tokens.size() > i + 1 && tokens[i] != best->first)
                tokens.clear();
    }
    return common;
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

/** Each joint's match, with Rigify's spine read as its pelvis and head (its highest spine.00n). */
std::vector<NameMatch> nameMatches(const Skeleton &skeleton)
{
    const std::vector<std::string> common = commonLeadingWords(skeleton);
    std::vector<NameMatch> matches(skeleton.size());
    std::map<Layer, int> topSpine; // per layer, the joint with the highest spine.00n
    for (int j = 0; j < skeleton.size(); ++j) {
        matches[j] = matchName(skeleton.names[j], common);
        const int index = rigifySpineIndex(skeleton.names[j]);
        const Layer layer = layerOf(tokenize(skeleton.names[j]));
        if (index <= 0)
            continue;
        auto [it, added] = topSpine.try_emplace(layer, j);
        if (!added && rigifySpineIndex(skeleton.names[it->second]) < index)
            it->second = j;
    }
    for (int j = 0; j < skeleton.size(); ++j) {
        const Layer layer = layerOf(tokenize(skeleton.names[j]));
        if (rigifySpineIndex(skeleton.names[j]) == 0 && topSpine.count(layer))
            matches[j] = {Part::Root, Side::None, 2};
    }
    for (const auto &[layer, j] : topSpine)
        if (rigifySpineIndex(skeleton.names[j]) >= 3) // a neck and a head above a chest
            matches[j] = {Part::Head, Side::None, 1};
    return matches;
}

bool isAncestorOf(const Skeleton &skeleton, int ancestor, int joint)
{
    for (int j = joint; j >= 0; j = skeleton.parents[j])
        if (j == ancestor)
            return true;
    return false;
}

int commonAncestorOf(const Skeleton &skeleton, int a, int b)
{
    for (int i = a; i >= 0; i = skeleton.parents[i])
        if (isAncestorOf(skeleton, i, b))
            return i;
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

// Deform layer first, then the best score, then the shallowest joint.
HumanoidMap humanoidMapFromNames(const Skeleton &skeleton)
{
    std::array<int, kExtremityCount + 1> best;
    std::array<std::tuple<int, int, int>, kExtremityCount + 1> rank; // (layer, score, -depth)
    best.fill(-1);
    const std::vector<NameMatch> matches = nameMatches(skeleton);
    for (int j = 0; j < skeleton.size(); ++j) {
        const int slot = slotOf(matches[j]);
        const Layer layer = layerOf(tokenize(skeleton.names[j]));
        if (slot < 0 || layer == kExcluded)
            continue;
        const std::tuple<int, int, int> r{layer, matches[j].score, -depthOf(skeleton, j)};
        if (best[slot] < 0 || r > rank[slot]) {
            best[slot] = j;
            rank[slot] = r;
        }
    }
    HumanoidMap map;
    std::copy_n(best.begin(), kExtremityCount, map.extremities.begin());
    map.root = best[kExtremityCount];
    // The root is where the spine and the legs meet. Daz's "pelvis" and Character Creator's
    // "CC_Base_Pelvis" carry only the legs (their "hip" carries both); a "root" joint may stand on
    // the floor above the hips.
    const int head = map.joint(Extremity::Head), lf = map.joint(Extremity::LeftFoot),
              rf = map.joint(Extremity::RightFoot);
    if (head >= 0 && lf >= 0 && rf >= 0) {
        const int meet = commonAncestorOf(skeleton, commonAncestorOf(skeleton, lf, rf), head);
        const bool weak = map.root >= 0 && std::get<1>(rank[kExtremityCount]) == 0;
        if (meet >= 0 && (map.root < 0 || weak || !isAncestorOf(skeleton, map.root, head)))
            map.root = meet;
    }
    return map;
}

} // namespace linea
