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

Prints a character's humanoid extremities and body lines as JSON on stdout.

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
            lines.push_back({{"id", line.id}, {"joints", names}});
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
