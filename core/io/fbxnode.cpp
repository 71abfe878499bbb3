#include "io/fbxnode.h"

#include <cstring>
#include <type_traits>

namespace linea::fbx {

namespace {

constexpr char kHeaderMagic[] = "Kaydara FBX Binary  "; // 20 chars + NUL written explicitly
constexpr unsigned char kFooterId[16] = {0xfa, 0xbc, 0xab, 0x09, 0xd0, 0xc8, 0xd4, 0x66,
                                         0xb1, 0x76, 0xfb, 0x83, 0x1c, 0xf7, 0x26, 0x7e};
constexpr unsigned char kFooterTail[16] = {0xf8, 0x5a, 0x8c, 0x6a, 0xde, 0xf5, 0xd9, 0x7e,
                                           0xec, 0xe9, 0x0c, 0xe3, 0x75, 0x8f, 0x29, 0x0b};
constexpr size_t kNullRecordSize = 13; // three uint32 and a uint8, all zero (version < 7500)

class Writer
{
public:
    std::string out;

    template <typename T>
    void pod(T v)
    {
        static_assert(std::is_trivially_copyable_v<T>);
        char buf[sizeof(T)];
        std::memcpy(buf, &v, sizeof(T)); // x86-64 and every target we build for are little-endian
        out.append(buf, sizeof(T));
    }
    void patchU32(size_t at, std::uint32_t v) { std::memcpy(&out[at], &v, 4); }
    void zeros(size_t n) { out.append(n, '\0'); }

    template <typename T>
    void array(char code, const std::vector<T> &values)
    {
        out.push_back(code);
        pod<std::uint32_t>(static_cast<std::uint32_t>(values.size()));
        pod<std::uint32_t>(0); // encoding: raw
        pod<std::uint32_t>(static_cast<std::uint32_t>(values.size() * sizeof(T)));
        const size_t at = out.size();
        out.resize(at + values.size() * sizeof(T));
        if (!values.empty())
            std::memcpy(&out[at], values.data(), values.size() * sizeof(T));
    }

    void property(const Property &p)
    {
        std::visit([this](const auto &v) { write(v); }, p);
    }

    void node(const Node &n)
    {
        const size_t start = out.size();
        pod<std::uint32_t>(0); // end offset, patched below
        pod<std::uint32_t>(static_cast<std::uint32_t>(n.properties.size()));
        pod<std::uint32_t>(0); // property list length, patched below
        out.push_back(static_cast<char>(n.name.size()));
        out += n.name;
        const size_t propsStart = out.size();
        for (const Property &p : n.properties)
            property(p);
        patchU32(start + 8, static_cast<std::uint32_t>(out.size() - propsStart));
        if (!n.children.empty() || n.nested) {
            for (const Node &c : n.children)
                node(c);
            zeros(kNullRecordSize);
        }
        patchU32(start, static_cast<std::uint32_t>(out.size()));
    }

private:
    void write(std::int16_t v) { out.push_back('Y'); pod(v); }
    void write(bool v) { out.push_back('C'); out.push_back(v ? 1 : 0); }
    void write(std::int32_t v) { out.push_back('I'); pod(v); }
    void write(float v) { out.push_back('F'); pod(v); }
    void write(double v) { out.push_back('D'); pod(v); }
    void write(std::int64_t v) { out.push_back('L'); pod(v); }
    void write(const std::string &s) { out.push_back('S'); pod<std::uint32_t>(s.size()); out += s; }
    void write(const Raw &r) { out.push_back('R'); pod<std::uint32_t>(r.bytes.size()); out += r.bytes; }
    void write(const std::vector<float> &v) { array('f', v); }
    void write(const std::vector<double> &v) { array('d', v); }
    void write(const std::vector<std::int64_t> &v) { array('l', v); }
    void write(const std::vector<std::int32_t> &v) { array('i', v); }
    void write(const std::vector<bool> &v)
    {
        std::vector<std::uint8_t> bytes(v.begin(), v.end());
        array('b', bytes);
    }
};

} // namespace

std::string objectName(const std::string &name, const std::string &cls)
{
    std::string s = name;
    s.push_back('\0');
    s.push_back('\x01');
    return s + cls;
}

std::string encodeBinary(const std::vector<Node> &topLevel, std::uint32_t version)
{
    Writer w;
    w.out.append(kHeaderMagic, 20);
    w.out.push_back('\0');
    w.out.push_back('\x1a');
    w.out.push_back('\0');
    w.pod<std::uint32_t>(version);
    for (const Node &n : topLevel)
        w.node(n);
    w.zeros(kNullRecordSize);

    w.out.append(reinterpret_cast<const char *>(kFooterId), 16);
    w.zeros(4);
    size_t pad = ((w.out.size() + 15) & ~size_t(15)) - w.out.size();
    w.zeros(pad == 0 ? 16 : pad);
    w.pod<std::uint32_t>(version);
    w.zeros(120);
    w.out.append(reinterpret_cast<const char *>(kFooterTail), 16);
    return w.out;
}

} // namespace linea::fbx
