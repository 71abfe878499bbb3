// Left-right pairs of a rig's joints, by name and by the humanoid map, and its sagittal plane.
#include "skeleton/mirrormap.h"

#include "skeleton/humanoidnames.h"

#include <algorithm>
#include <cctype>

namespace linea {

namespace {

std::string lower(std::string_view s)
{
    std::string out(s);
    for (char &c : out)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

/** A side word's counterpart in the same case ("Left" -> "Right", "l" -> "r"), or "". */
std::string swappedSide(std::string_view word)
{
    static const std::pair<const char *, const char *> kSides[] = {
        {"left", "right"}, {"l", "r"}, {"lf", "rt"}, {"lft", "rgt"}};
    const std::string w = lower(word);
    for (const auto &[a, b] : kSides) {
        std::string other;
        if (w == a)
            other = b;
        else if (w == b)
            other = a;
        else
            continue;
        const bool allUpper =
            std::all_of(word.begin(), word.end(), [](unsigned char c) { return std::isupper(c); });
        const bool firstUpper = std::isupper(static_cast<unsigned char>(word.front()));
        for (size_t i = 0; i < other.size(); ++i)
            if (allUpper || (i == 0 && firstUpper))
                other[i] = static_cast<char>(std::toupper(static_cast<unsigned char>(other[i])));
        return other;
    }
    return {};
}

/** The name with a glued side prefix swapped ("lhumerus" -> "rhumerus"), every such word tried. */
std::vector<std::string> gluedCandidates(const std::string &name)
{
    std::vector<std::string> out;
    for (const NameWord &w : nameWords(name)) {
        const std::string word = name.substr(w.begin, w.end - w.begin);
        for (const auto &[a, b] : {std::pair{"left", "right"}, {"right", "left"}, {"l", "r"}, {"r", "l"}}) {
            const std::string prefix = a;
            const std::string lw = lower(word);
            if (lw.size() < prefix.size() + 3 || lw.compare(0, prefix.size(), prefix) != 0)
                continue; // a side and at least a three-letter part: "lhand", not "lip"
            std::string swapped = std::string(b);
            if (std::isupper(static_cast<unsigned char>(word.front())))
                swapped[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(swapped[0])));
            out.push_back(name.substr(0, w.begin) + swapped + word.substr(prefix.size()) +
                          name.substr(w.end));
        }
    }
    return out;
}

void pairByNames(const Skeleton &s, std::vector<int> &partner)
{
    for (int j = 0; j < s.size(); ++j) {
        if (partner[j] != j)
            continue;
        std::vector<std::string> candidates;
        if (std::string m = mirroredJointName(s.names[j]); !m.empty())
            candidates.push_back(std::move(m));
        for (std::string &c : gluedCandidates(s.names[j]))
            candidates.push_back(std::move(c));
        for (const std::string &c : candidates) {
            const int k = s.find(c);
            if (k >= 0 && k != j && partner[k] == k) {
                partner[j] = k;
                partner[k] = j;
                break;
            }
        }
    }
}

/** Pairs a and b when both are unpaired, then their children one by one when they have as many. */
void pairSubtrees(const std::vector<std::vector<int>> &children, int a, int b, std::vector<int> &partner)
{
    if (a == b)
        return;
    if (partner[a] == a && partner[b] == b) {
        partner[a] = b;
        partner[b] = a;
    }
    if (children[a].size() != children[b].size())
        return;
    for (size_t i = 0; i < children[a].size(); ++i)
        pairSubtrees(children, children[a][i], children[b][i], partner);
}

/** The chain from j up to (not including) the first joint that is also an ancestor of `other`. */
std::vector<int> chainBelowCommon(const Skeleton &s, int j, int other)
{
    std::vector<bool> aboveOther(s.size(), false);
    for (int k = other; k >= 0; k = s.parents[k])
        aboveOther[k] = true;
    std::vector<int> chain;
    for (int k = j; k >= 0 && !aboveOther[k]; k = s.parents[k])
        chain.push_back(k);
    return chain;
}

void pairByHumanoid(const Skeleton &s, const HumanoidMap &h, std::vector<int> &partner)
{
    const auto children = s.children();
    for (const auto &[l, r] : {std::pair{Extremity::LeftHand, Extremity::RightHand},
                               std::pair{Extremity::LeftFoot, Extremity::RightFoot}}) {
        const int a = h.joint(l), b = h.joint(r);
        if (a < 0 || b < 0 || a >= s.size() || b >= s.size() || a == b)
            continue;
        const std::vector<int> ca = chainBelowCommon(s, a, b), cb = chainBelowCommon(s, b, a);
        if (ca.size() == cb.size())
            for (size_t i = 1; i < ca.size(); ++i) // the extremities themselves: pairSubtrees
                if (partner[ca[i]] == ca[i] && partner[cb[i]] == cb[i]) {
                    partner[ca[i]] = cb[i];
                    partner[cb[i]] = ca[i];
                }
        pairSubtrees(children, a, b, partner);
    }
}

/** The mean left-right direction of the pairs at rest, horizontal; X when there is none. */
Vec3 sagittalNormal(const Skeleton &s, const std::vector<int> &partner)
{
    const auto rest = restWorldTransforms(s);
    Vec3 reference = Vec3::Zero();
    for (int j = 0; j < s.size(); ++j) { // the widest pair sets the sign the others add with
        const Vec3 d = rest[j].translation - rest[partner[j]].translation;
        if (d.norm() > reference.norm())
            reference = d;
    }
    Vec3 sum = Vec3::Zero();
    for (int j = 0; j < s.size(); ++j)
        if (partner[j] > j) {
            const Vec3 d = rest[j].translation - rest[partner[j]].translation;
            sum += d.dot(reference) < 0 ? Vec3(-d) : d;
        }
    sum.y() = 0; // the sagittal plane is vertical: Y is up (docs/conventions.md)
    return sum.norm() > 1e-9 ? Vec3(sum.normalized()) : Vec3::UnitX();
}

} // namespace

int MirrorMap::pairCount() const
{
    int pairs = 0;
    for (size_t j = 0; j < partner.size(); ++j)
        pairs += partner[j] > static_cast<int>(j);
    return pairs;
}

std::string mirroredJointName(std::string_view name)
{
    std::string out(name);
    bool swapped = false;
    // From the end, so earlier word offsets stay valid when a word changes length.
    const std::vector<NameWord> words = nameWords(name);
    for (auto w = words.rbegin(); w != words.rend(); ++w) {
        const std::string other = swappedSide(name.substr(w->begin, w->end - w->begin));
        if (other.empty())
            continue;
        out.replace(w->begin, w->end - w->begin, other);
        swapped = true;
    }
    return swapped ? out : std::string();
}

MirrorMap mirrorMap(const Skeleton &skeleton, const std::optional<HumanoidMap> &humanoid)
{
    MirrorMap map;
    map.partner.resize(skeleton.size());
    for (int j = 0; j < skeleton.size(); ++j)
        map.partner[j] = j;
    if (skeleton.size() == 0)
        return map;
    pairByNames(skeleton, map.partner);
    if (humanoid)
        pairByHumanoid(skeleton, *humanoid, map.partner);
    map.normal = sagittalNormal(skeleton, map.partner);
    map.origin = skeleton.restTranslations[0];
    return map;
}

} // namespace linea
