#pragma once
// Private to the FBX writer: building the FBX node tree of a scene, section by section.

#include "io/fbxnode.h"
#include "io/fbxwriter.h"

#include <cstdint>
#include <vector>

namespace linea::fbx {

constexpr std::int64_t kTicksPerSecond = 46186158000LL; // FBX time unit: 1/46,186,158,000 s

/** An OO or OP connection: child object id, parent id (0 = the scene), and for OP a property. */
struct Connection {
    std::int64_t child, parent;
    std::string property; ///< empty for OO
};

/** Accumulates the Objects and Connections sections and the object counts for Definitions. */
class SceneBuilder
{
public:
    std::int64_t newId() { return mNextId++; }
    Node &addObject(Node object, const std::string &type);
    void connect(std::int64_t child, std::int64_t parent) { mConnections.push_back({child, parent, {}}); }
    void connectProperty(std::int64_t child, std::int64_t parent, std::string property)
    {
        mConnections.push_back({child, parent, std::move(property)});
    }

    /** Moves the objects out: call once, after every object was added. */
    Node takeObjectsNode();
    Node connectionsNode() const;
    Node definitionsNode() const;

private:
    std::int64_t mNextId = 1000000;
    std::vector<Node> mObjects;
    std::vector<std::pair<std::string, int>> mCounts;
    std::vector<Connection> mConnections;
};

/** A Properties70 "P" entry. */
template <typename... Vs>
Node property70(const std::string &name, const std::string &type, const std::string &label,
                const std::string &flags, Vs... values)
{
    return Node("P", name, type, label, flags, values...);
}

std::vector<Node> headerNodes();
/** unitScaleFactor: centimetres per file unit (1 for a file in cm, 100 for one in metres). */
Node globalSettingsNode(double fps, std::int64_t start, std::int64_t stop, double unitScaleFactor);
Node documentsNode(const std::string &takeName);
Node takesNode(const std::string &takeName, std::int64_t start, std::int64_t stop);

std::int64_t frameToTicks(double frame, double fps);
std::vector<double> matrixArray(const Mat4 &m); ///< column-major, as FBX stores matrices

} // namespace linea::fbx
