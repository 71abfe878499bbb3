#include "io/fbxscene.h"

#include <cmath>

namespace linea::fbx {

Node &SceneBuilder::addObject(Node object, const std::string &type)
{
    bool counted = false;
    for (auto &[name, count] : mCounts)
        if (name == type) {
            ++count;
            counted = true;
        }
    if (!counted)
        mCounts.emplace_back(type, 1);
    mObjects.push_back(std::move(object));
    return mObjects.back();
}

Node SceneBuilder::takeObjectsNode()
{
    Node objects("Objects");
    objects.children = std::move(mObjects);
    mObjects.clear();
    return objects;
}

Node SceneBuilder::connectionsNode() const
{
    Node connections("Connections");
    for (const Connection &c : mConnections) {
        if (c.property.empty())
            connections.add("C", std::string("OO"), c.child, c.parent);
        else
            connections.add("C", std::string("OP"), c.child, c.parent, c.property);
    }
    return connections;
}

Node SceneBuilder::definitionsNode() const
{
    Node defs("Definitions");
    defs.add("Version", std::int32_t(100));
    int total = 1;
    for (const auto &entry : mCounts)
        total += entry.second;
    defs.add("Count", std::int32_t(total));
    Node &gs = defs.add("ObjectType", std::string("GlobalSettings"));
    gs.add("Count", std::int32_t(1));
    for (const auto &[type, count] : mCounts) {
        Node &t = defs.add("ObjectType", type);
        t.add("Count", std::int32_t(count));
    }
    return defs;
}

std::vector<Node> headerNodes()
{
    Node ext("FBXHeaderExtension");
    ext.add("FBXHeaderVersion", std::int32_t(1003));
    ext.add("FBXVersion", std::int32_t(7400));
    ext.add("EncryptionType", std::int32_t(0));
    Node &stamp = ext.add("CreationTimeStamp");
    stamp.add("Version", std::int32_t(1000));
    // A fixed stamp keeps exports byte-reproducible; nothing reads it for meaning.
    for (auto [name, value] : {std::pair{"Year", 2026}, {"Month", 1}, {"Day", 1}, {"Hour", 0},
                               {"Minute", 0}, {"Second", 0}, {"Millisecond", 0}})
        stamp.add(name, std::int32_t(value));
    ext.add("Creator", std::string("Linea"));

    const unsigned char fileId[16] = {0x28, 0xb3, 0x2a, 0xeb, 0xb6, 0x24, 0xcc, 0xc2,
                                      0xbf, 0xc8, 0xb0, 0x2a, 0xa9, 0x2b, 0xfc, 0xf1};
    std::vector<Node> nodes;
    nodes.push_back(std::move(ext));
    nodes.emplace_back("FileId", Raw{std::string(reinterpret_cast<const char *>(fileId), 16)});
    nodes.emplace_back("CreationTime", std::string("1970-01-01 10:00:00:000"));
    nodes.emplace_back("Creator", std::string("Linea"));
    return nodes;
}

Node globalSettingsNode(double fps, std::int64_t start, std::int64_t stop, double unitScaleFactor)
{
    Node gs("GlobalSettings");
    gs.add("Version", std::int32_t(1000));
    Node &p = gs.add("Properties70");
    // Y up, +Z front, +X right: our world axes (docs/conventions.md).
    p.add(property70("UpAxis", "int", "Integer", "", std::int32_t(1)));
    p.add(property70("UpAxisSign", "int", "Integer", "", std::int32_t(1)));
    p.add(property70("FrontAxis", "int", "Integer", "", std::int32_t(2)));
    p.add(property70("FrontAxisSign", "int", "Integer", "", std::int32_t(1)));
    p.add(property70("CoordAxis", "int", "Integer", "", std::int32_t(0)));
    p.add(property70("CoordAxisSign", "int", "Integer", "", std::int32_t(1)));
    p.add(property70("OriginalUpAxis", "int", "Integer", "", std::int32_t(1)));
    p.add(property70("OriginalUpAxisSign", "int", "Integer", "", std::int32_t(1)));
    // Centimetres per file unit: 1 for centimetres, 100 for metres.
    p.add(property70("UnitScaleFactor", "double", "Number", "", unitScaleFactor));
    p.add(property70("OriginalUnitScaleFactor", "double", "Number", "", unitScaleFactor));
    p.add(property70("TimeMode", "enum", "", "", std::int32_t(14))); // eCustom: use CustomFrameRate
    p.add(property70("TimeProtocol", "enum", "", "", std::int32_t(2)));
    p.add(property70("SnapOnFrameMode", "enum", "", "", std::int32_t(0)));
    p.add(property70("TimeSpanStart", "KTime", "Time", "", start));
    p.add(property70("TimeSpanStop", "KTime", "Time", "", stop));
    p.add(property70("CustomFrameRate", "double", "Number", "", fps));
    return gs;
}

Node documentsNode(const std::string &takeName)
{
    Node docs("Documents");
    docs.add("Count", std::int32_t(1));
    Node &doc = docs.add("Document", std::int64_t(1), objectName("Scene", "Scene"), std::string("Scene"));
    Node &p = doc.add("Properties70");
    p.add(property70("SourceObject", "object", "", ""));
    p.add(property70("ActiveAnimStackName", "KString", "", "", takeName));
    doc.add("RootNode", std::int64_t(0));
    return docs;
}

Node takesNode(const std::string &takeName, std::int64_t start, std::int64_t stop)
{
    Node takes("Takes");
    takes.add("Current", takeName);
    Node &take = takes.add("Take", takeName);
    take.add("FileName", takeName + ".tak");
    take.add("LocalTime", start, stop);
    take.add("ReferenceTime", start, stop);
    return takes;
}

std::int64_t frameToTicks(double frame, double fps)
{
    return static_cast<std::int64_t>(std::llround(frame / fps * static_cast<double>(kTicksPerSecond)));
}

std::vector<double> matrixArray(const Mat4 &m)
{
    std::vector<double> a(16);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            a[c * 4 + r] = m(r, c);
    return a;
}

} // namespace linea::fbx
