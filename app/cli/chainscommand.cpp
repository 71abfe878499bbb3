// linea-cli chains: a character's extremities and body lines as JSON.
#include "cli/args.h"
#include "cli/commands.h"

#include "character/character.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>

namespace linea::cli {

namespace {

const char *kUsage = R"(usage: linea-cli chains --character SPEC

Prints a character's humanoid extremities and body lines as JSON on stdout: each line's
joints, its tips beyond its end joints (an extremity's own tip where no end site marks it:
a head carrying a face, a hand its fingers, a foot its toes), and the joints riding with them.

Options:
  --character SPEC  builtin:mannequin, or a rig file (BVH, FBX, glTF/GLB, Collada, .x);
                    a relative path is taken from the current directory
  -h, --help        show this help
)";

nlohmann::ordered_json chainsJson(const Character &character, const std::string &spec)
{
    const Skeleton &skeleton = character.skeleton;
    nlohmann::ordered_json out;
    out["character"] = spec;
    out["humanoid"] = character.humanoid.has_value();
    if (character.humanoid) {
        nlohmann::ordered_json extremities;
        extremities["root"] = skeleton.names[character.humanoid->root];
        for (int e = 0; e < kExtremityCount; ++e)
            extremities[extremityId(static_cast<Extremity>(e))] =
                skeleton.names[character.humanoid->extremities[e]];
        out["extremities"] = extremities;
    }
    auto listed = [&](const std::vector<BodyLine> &from) {
        nlohmann::ordered_json lines = nlohmann::ordered_json::array();
        for (const BodyLine &line : from) {
            nlohmann::ordered_json names = nlohmann::ordered_json::array();
            for (int j : line.joints)
                names.push_back(skeleton.names[j]);
            // Issue 26: where the line ends beyond its first and last joint (an extremity's own
            // tip, in that joint's frame), and the joints that ride with those ends.
            nlohmann::ordered_json tips = nlohmann::ordered_json::array();
            for (const LineTip &tip : line.tips)
                tips.push_back(tip.present() ? nlohmann::ordered_json{{"joint", skeleton.names[tip.joint]},
                                                                       {"offset", {tip.offset.x(), tip.offset.y(), tip.offset.z()}}}
                                             : nlohmann::ordered_json());
            nlohmann::ordered_json riders = nlohmann::ordered_json::array();
            for (int j : lineRiders(skeleton, line))
                riders.push_back(skeleton.names[j]);
            lines.push_back({{"id", line.id}, {"joints", names}, {"tips", tips}, {"riders", riders}});
        }
        return lines;
    };
    out["body_lines"] = listed(character.bodyLines);
    out["limb_lines"] = listed(character.limbLines); // issue 15: a stroke's body_line may name one
    return out;
}

} // namespace

int runChains(const std::vector<std::string> &args)
{
    Args parsed({"--character"}, {});
    if (!parsed.parse(args))
        return badInput(parsed.error());
    if (parsed.has("--help") || parsed.has("-h")) {
        std::cout << kUsage;
        return kExitOk;
    }
    if (!parsed.positionals().empty())
        return badInput("unexpected argument '" + parsed.positionals().front() + "' (see --help)");
    const std::optional<std::string> spec = parsed.value("--character");
    if (!spec)
        return badInput("chains needs --character SPEC (builtin:mannequin or a rig file)");
    Expected<Character> character = loadCharacter(*spec, std::filesystem::current_path());
    if (!character)
        return badInput(character.message());
    std::cout << chainsJson(*character, *spec).dump(2) << '\n';
    return kExitOk;
}

} // namespace linea::cli
