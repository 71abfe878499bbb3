#pragma once
// io/: file formats — project-independent readers and writers (BVH, FBX, glTF) and atomic writes.

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace linea::fbx {

/** A raw byte blob, FBX property type 'R'. */
struct Raw {
    std::string bytes;
};

/**
 * One FBX property: the scalar types Y C I F D L S R and the array types f d l i b
 * ("FBX Binary File Encoding"). Arrays are written raw (encoding 0).
 */
using Property = std::variant<std::int16_t, bool, std::int32_t, float, double, std::int64_t, std::string, Raw,
                              std::vector<float>, std::vector<double>, std::vector<std::int64_t>,
                              std::vector<std::int32_t>, std::vector<bool>>;

/** A node of the FBX tree: a name, properties, and nested nodes. */
struct Node {
    std::string name;
    std::vector<Property> properties;
    std::vector<Node> children;
    /** Write a (possibly empty) nested list: some readers (Assimp) require AnimationLayer to have one. */
    bool nested = false;

    Node() = default;
    explicit Node(std::string n) : name(std::move(n)) {}
    template <typename... Ps>
    Node(std::string n, Ps &&...ps) : name(std::move(n))
    {
        (properties.emplace_back(std::forward<Ps>(ps)), ...);
    }

    Node &add(Node child)
    {
        children.push_back(std::move(child));
        return children.back();
    }
    template <typename... Ps>
    Node &add(std::string n, Ps &&...ps)
    {
        return add(Node(std::move(n), std::forward<Ps>(ps)...));
    }
};

/** "Name\x00\x01Class", the form FBX uses for object names. */
std::string objectName(const std::string &name, const std::string &cls);

/**
 * Encodes top-level nodes as a binary FBX file of the given version (below 7500: 32-bit offsets,
 * 13-byte null records after nested lists and at the end of the top level), with the footer.
 */
std::string encodeBinary(const std::vector<Node> &topLevel, std::uint32_t version = 7400);

} // namespace linea::fbx
