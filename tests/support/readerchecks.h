#pragma once
// Runs the readers we did not write on our exports: three.js' BVHLoader and FBXLoader (Node),
// a re-implementation of the Maya community import script (python3), Blender. Each check script
// takes the file and an EXPECTED.json of our world joint positions (tests/readers/, tests/blender/).

#include "externaltools.h"

#include "io/bvhwriter.h"
#include "skeleton/skeleton.h"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace linea::test {

/** Where setup.sh installs the npm packages of tests/readers/package.json. */
inline std::filesystem::path nodeReadersDir()
{
    if (const char *dir = std::getenv("LINEA_NODE_DIR"); dir && *dir)
        return dir;
    const char *home = std::getenv("HOME");
    return std::filesystem::path(home && *home ? home : "/root") / ".cache/linea/node";
}

/** node and three.js, or nullopt with `why` saying what is missing and how to get it. */
inline std::optional<std::filesystem::path> findNode(std::string &why)
{
    const auto node = findProgram("node");
    if (!node) {
        why = "Node is not installed (./setup.sh test installs nodejs and npm)";
        return std::nullopt;
    }
    if (!std::filesystem::exists(nodeReadersDir() / "node_modules/three/examples/jsm/loaders/BVHLoader.js")) {
        why = "three.js is not installed in " + nodeReadersDir().string() + " (./setup.sh test installs it)";
        return std::nullopt;
    }
    return node;
}

/** node tests/readers/three_check.mjs bvh|fbx FILE EXPECTED NODE_DIR */
inline ToolRun runThreeCheck(const std::filesystem::path &node, const std::string &mode,
                             const std::filesystem::path &file, const std::filesystem::path &expected)
{
    return runTool({node.string(), std::string(LINEA_SOURCE_DIR) + "/tests/readers/three_check.mjs", mode,
                    file.string(), expected.string(), nodeReadersDir().string()});
}

/** python3 tests/readers/maya_script_bvh.py FILE EXPECTED */
inline ToolRun runMayaScriptCheck(const std::filesystem::path &file, const std::filesystem::path &expected)
{
    const auto python = findProgram("python3");
    if (!python)
        return {127, "python3 is not installed"};
    return runTool({python->string(), std::string(LINEA_SOURCE_DIR) + "/tests/readers/maya_script_bvh.py",
                    file.string(), expected.string()});
}

/**
 * Our joints as a reader of our file names them. BVH: bvhJointNames, a leaf written as an End
 * Site is the "tail" of its parent's bone; FBX and glTF: the rig's names, each the "head" of its bone.
 */
inline nlohmann::json readerJoints(const Skeleton &s, bool bvh)
{
    nlohmann::json joints = nlohmann::json::array();
    const auto names = bvh ? bvhJointNames(s) : s.names;
    const auto endSites = bvh ? bvhEndSites(s) : std::vector<bool>(s.names.size(), false);
    for (int j = 0; j < s.size(); ++j)
        joints.push_back({{"name", s.names[j]},
                          {"bone", endSites[j] ? names[s.parents[j]] : names[j]},
                          {"at", endSites[j] ? "tail" : "head"}});
    return joints;
}

/**
 * EXPECTED.json of the check scripts: world joint positions of `pose(f)` for each f in frames,
 * times `scale` (the file's units), and the height tolerances are relative to.
 */
inline nlohmann::json expectedPositions(const Skeleton &s, bool bvh, double height, double fps,
                                        const std::vector<int> &frames, const std::function<Pose(int)> &pose,
                                        double scale = 1.0)
{
    nlohmann::json j;
    j["height"] = height * scale;
    j["fps"] = fps;
    j["joints"] = readerJoints(s, bvh);
    j["frames"] = nlohmann::json::object();
    for (int f : frames) {
        nlohmann::json rows = nlohmann::json::array();
        for (const Vec3 &p : worldPositions(s, pose(f)))
            rows.push_back({p.x() * scale, p.y() * scale, p.z() * scale});
        j["frames"][std::to_string(f)] = std::move(rows);
    }
    return j;
}

inline void writeJson(const std::filesystem::path &path, const nlohmann::json &j)
{
    std::ofstream(path) << j.dump();
}

/** The "max_error" of a check script's "...: ok {json}" line, or -1. */
inline double reportedError(const std::string &output)
{
    const size_t ok = output.rfind(": ok {");
    if (ok == std::string::npos)
        return -1;
    const size_t end = output.find('\n', ok);
    auto report = nlohmann::json::parse(output.substr(ok + 5, end == std::string::npos ? end : end - ok - 5),
                                        nullptr, false);
    return report.is_object() && report.contains("max_error") ? report["max_error"].get<double>() : -1;
}

} // namespace linea::test
