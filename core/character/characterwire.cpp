#include "character/characterwire.h"

#include <cstdint>
#include <cstring>
#include <type_traits>

namespace linea {

namespace {

constexpr char kMagic[8] = {'L', 'N', 'C', 'H', 'A', 'R', '0', '2'};

template <typename T> constexpr bool kRawBytes = std::is_trivially_copyable_v<T>;
template <> constexpr bool kRawBytes<Vec3f> = true; // Eigen's fixed vectors are plain arrays of scalars
static_assert(sizeof(Vec3f) == 3 * sizeof(float));

class Writer
{
public:
    template <typename T> void pod(const T &value)
    {
        static_assert(std::is_trivially_copyable_v<T>);
        mOut.append(reinterpret_cast<const char *>(&value), sizeof value);
    }
    void text(const std::string &s)
    {
        pod<std::uint64_t>(s.size());
        mOut.append(s);
    }
    template <typename T> void array(const std::vector<T> &values)
    {
        static_assert(kRawBytes<T>);
        pod<std::uint64_t>(values.size());
        mOut.append(reinterpret_cast<const char *>(values.data()), values.size() * sizeof(T));
    }
    std::string take() { return std::move(mOut); }

private:
    std::string mOut;
};

/** Reads with bounds checks: past the end, ok() turns false and every read yields zeros. */
class Reader
{
public:
    explicit Reader(std::string_view bytes) : mBytes(bytes) {}
    bool ok() const { return mOk; }
    bool atEnd() const { return mAt == mBytes.size(); }

    template <typename T> T pod()
    {
        T value{};
        if (take(sizeof value))
            std::memcpy(&value, mBytes.data() + mAt - sizeof value, sizeof value);
        return value;
    }
    std::string text()
    {
        const auto size = count(1);
        return take(size) ? std::string(mBytes.substr(mAt - size, size)) : std::string();
    }
    template <typename T> std::vector<T> array()
    {
        static_assert(kRawBytes<T>);
        const auto size = count(sizeof(T));
        std::vector<T> values(mOk ? size : 0);
        if (take(size * sizeof(T)) && size > 0)
            std::memcpy(static_cast<void *>(values.data()), mBytes.data() + mAt - size * sizeof(T),
                        size * sizeof(T));
        return values;
    }
    /** An element count that the remaining bytes can hold (so garbage never allocates much). */
    size_t count(size_t elementSize)
    {
        const auto n = pod<std::uint64_t>();
        if (!mOk || n > (mBytes.size() - mAt) / elementSize) {
            mOk = false;
            return 0;
        }
        return static_cast<size_t>(n);
    }

private:
    bool take(size_t n)
    {
        if (!mOk || n > mBytes.size() - mAt) {
            mOk = false;
            return false;
        }
        mAt += n;
        return true;
    }

    std::string_view mBytes;
    size_t mAt = 0;
    bool mOk = true;
};

struct Joint {
    std::int32_t parent;
    double translation[3];
    double rotation[4]; // w, x, y, z
};

void writeSkeleton(Writer &w, const Skeleton &s)
{
    w.pod<std::uint64_t>(s.names.size());
    for (int j = 0; j < s.size(); ++j) {
        w.text(s.names[j]);
        const Vec3 &t = s.restTranslations[j];
        const Quat &q = s.restRotations[j];
        w.pod(Joint{s.parents[j], {t.x(), t.y(), t.z()}, {q.w(), q.x(), q.y(), q.z()}});
    }
}

Skeleton readSkeleton(Reader &r)
{
    Skeleton s;
    const size_t joints = r.count(sizeof(std::uint64_t) + sizeof(Joint));
    for (size_t j = 0; j < joints && r.ok(); ++j) {
        s.names.push_back(r.text());
        const auto joint = r.pod<Joint>();
        s.parents.push_back(joint.parent);
        s.restTranslations.emplace_back(joint.translation[0], joint.translation[1], joint.translation[2]);
        s.restRotations.emplace_back(joint.rotation[0], joint.rotation[1], joint.rotation[2],
                                     joint.rotation[3]);
    }
    return s;
}

void writeMesh(Writer &w, const SkinnedMesh &m)
{
    w.text(m.name);
    w.pod<std::uint8_t>((m.closed ? 1 : 0) | (m.standIn ? 2 : 0));
    w.array(m.positions);
    w.array(m.normals);
    w.array(m.colors);
    w.array(m.joints);
    w.array(m.weights);
    w.array(m.indices);
}

SkinnedMesh readMesh(Reader &r)
{
    SkinnedMesh m;
    m.name = r.text();
    const auto flags = r.pod<std::uint8_t>();
    m.closed = (flags & 1) != 0;
    m.standIn = (flags & 2) != 0;
    m.positions = r.array<Vec3f>();
    m.normals = r.array<Vec3f>();
    m.colors = r.array<Vec3f>();
    m.joints = r.array<std::array<int, 4>>();
    m.weights = r.array<std::array<float, 4>>();
    m.indices = r.array<std::uint32_t>();
    return m;
}

/**
 * What the app indexes with must be in range: a damaged or foreign answer would otherwise make
 * the canvas or the skinning read out of bounds.
 */
bool meshFits(const SkinnedMesh &m, int jointCount)
{
    const size_t n = m.positions.size();
    auto perVertex = [n](size_t size) { return size == 0 || size == n; };
    if (!perVertex(m.normals.size()) || !perVertex(m.colors.size()) || !perVertex(m.joints.size()) ||
        m.weights.size() != m.joints.size() || m.indices.size() % 3 != 0)
        return false;
    for (std::uint32_t i : m.indices)
        if (i >= n)
            return false;
    for (const auto &four : m.joints)
        for (int j : four)
            if (j < 0 || j >= jointCount)
                return false;
    return true;
}

} // namespace

std::string encodeImportResult(const Expected<Character> &result)
{
    Writer w;
    w.pod(kMagic);
    w.pod<std::uint8_t>(result ? 1 : 0);
    if (!result) {
        w.text(result.message());
        return w.take();
    }
    w.text(result->spec);
    w.pod(result->metresPerUnit);
    writeSkeleton(w, result->skeleton);
    w.pod<std::uint64_t>(result->meshes.size());
    for (const SkinnedMesh &mesh : result->meshes)
        writeMesh(w, mesh);
    return w.take();
}

Expected<Character> decodeImportResult(std::string_view bytes, const std::string &file)
{
    const Error malformed =
        makeError("cannot import '" + file + "': the import program's answer was cut short or malformed");
    Reader r(bytes);
    const auto magic = r.pod<std::array<char, sizeof kMagic>>();
    if (!r.ok() || std::memcmp(magic.data(), kMagic, sizeof kMagic) != 0)
        return malformed;
    const bool ok = r.pod<std::uint8_t>() != 0;
    if (!ok) {
        std::string message = r.text();
        return r.ok() && r.atEnd() && !message.empty() ? makeError(std::move(message)) : malformed;
    }
    Character c;
    c.spec = r.text();
    c.metresPerUnit = r.pod<double>();
    c.skeleton = readSkeleton(r);
    const size_t meshes = r.count(1);
    for (size_t i = 0; i < meshes && r.ok(); ++i)
        c.meshes.push_back(readMesh(r));
    if (!r.ok() || !r.atEnd())
        return malformed;
    for (const SkinnedMesh &mesh : c.meshes)
        if (!meshFits(mesh, c.skeleton.size()))
            return malformed;
    return c;
}

} // namespace linea
