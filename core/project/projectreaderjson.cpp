// The fast path of project parsing: a strict recursive-descent JSON reader that builds the same
// DOM as projectdom::parse (nlohmann's SAX lexer reads a character at a time through a token
// buffer and strtod; this reads the mapped text in place and converts with std::from_chars).
#include "project/projectreaderjson.h"

#include <charconv>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace linea::projectjson {

namespace {

using json = nlohmann::json;

// Where a value sits, as far as point packing cares: root{keyframes}[i]{strokes}[j]{points}.
enum class Where { Other, Root, Keyframes, Keyframe, Strokes, Stroke };

bool isDigit(char c)
{
    return c >= '0' && c <= '9';
}

// Length of the UTF-8 sequence starting at s (RFC 3629, as nlohmann accepts it), 0 if invalid.
size_t utf8Length(const unsigned char *s, const unsigned char *end)
{
    auto cont = [&](size_t i, unsigned char lo = 0x80, unsigned char hi = 0xBF) {
        return s + i < end && s[i] >= lo && s[i] <= hi;
    };
    const unsigned char c = s[0];
    if (c >= 0xC2 && c <= 0xDF)
        return cont(1) ? 2 : 0;
    if (c >= 0xE0 && c <= 0xEF) {
        const unsigned char lo = c == 0xE0 ? 0xA0 : 0x80, hi = c == 0xED ? 0x9F : 0xBF;
        return cont(1, lo, hi) && cont(2) ? 3 : 0;
    }
    if (c >= 0xF0 && c <= 0xF4) {
        const unsigned char lo = c == 0xF0 ? 0x90 : 0x80, hi = c == 0xF4 ? 0x8F : 0xBF;
        return cont(1, lo, hi) && cont(2) && cont(3) ? 4 : 0;
    }
    return 0;
}

class Parser
{
public:
    Parser(std::string_view text, long long maxValues)
        : mP(text.data()), mEnd(text.data() + text.size()), mMaxValues(maxValues)
    {
    }

    bool document(json &out)
    {
        return value(out, Where::Root, 0) && (skipSpace(), mP == mEnd);
    }

private:
    void skipSpace()
    {
        while (mP < mEnd && (*mP == ' ' || *mP == '\n' || *mP == '\r' || *mP == '\t'))
            ++mP;
    }

    bool consume(char c)
    {
        skipSpace();
        if (mP == mEnd || *mP != c)
            return false;
        ++mP;
        return true;
    }

    bool literal(const char *word, json &out, json value)
    {
        const size_t n = std::strlen(word);
        if (static_cast<size_t>(mEnd - mP) < n || std::memcmp(mP, word, n) != 0)
            return false;
        mP += n;
        out = std::move(value);
        return true;
    }

    bool value(json &out, Where where, int depth)
    {
        skipSpace();
        if (mP == mEnd || !countValue())
            return false;
        // depth counts the containers around this value: a container here is level depth + 1.
        const bool roomForOneMore = depth < jsonlimits::kMaxNesting;
        switch (*mP) {
        case '{': return roomForOneMore && object(out, where, depth);
        case '[': return roomForOneMore && array(out, where, depth);
        case '"': {
            std::string s;
            if (!string(s))
                return false;
            out = std::move(s);
            return true;
        }
        case 't': return literal("true", out, json(true));
        case 'f': return literal("false", out, json(false));
        case 'n': return literal("null", out, json(nullptr));
        default: return number(out);
        }
    }

    static Where memberWhere(Where parent, const std::string &key)
    {
        if (parent == Where::Root && key == "keyframes")
            return Where::Keyframes;
        if (parent == Where::Keyframe && key == "strokes")
            return Where::Strokes;
        return Where::Other;
    }

    bool object(json &out, Where where, int depth)
    {
        ++mP; // '{'
        out = json::object();
        auto &members = out.get_ref<json::object_t &>();
        if (consume('}'))
            return true;
        do {
            std::string key;
            skipSpace();
            if (mP == mEnd || *mP != '"' || !string(key) || !consume(':'))
                return false;
            json &slot = members[key]; // a repeated key keeps the last value, as nlohmann does
            skipSpace();
            if (where == Where::Stroke && key == "points" && mP < mEnd && *mP == '[') {
                if (!countValue() || !points(slot))
                    return false;
            } else if (!value(slot, memberWhere(where, key), depth + 1)) {
                return false;
            }
        } while (consume(','));
        return consume('}');
    }

    bool array(json &out, Where where, int depth)
    {
        ++mP; // '['
        out = json::array();
        auto &items = out.get_ref<json::array_t &>();
        if (consume(']'))
            return true;
        const Where inner =
            where == Where::Keyframes ? Where::Keyframe : where == Where::Strokes ? Where::Stroke : Where::Other;
        do {
            items.emplace_back();
            if (!value(items.back(), inner, depth + 1))
                return false;
        } while (consume(','));
        return consume(']');
    }

    // A list of [x, y] pairs, packed as projectdom does; any other shape gives up.
    bool points(json &out)
    {
        ++mP; // '['
        mFlat.clear();
        if (!consume(']')) {
            do {
                double x = 0, y = 0;
                // The pair and its numbers count as the reference parser counts them.
                if (!countValue() || !consume('[') || !pointNumber(x) || !consume(',') || !pointNumber(y) ||
                    !consume(']'))
                    return false;
                mFlat.push_back(x);
                mFlat.push_back(y);
            } while (consume(','));
            if (!consume(']'))
                return false;
        }
        out = json::binary(json::binary_t::container_type(mFlat.size() * sizeof(double)));
        if (!mFlat.empty())
            std::memcpy(out.get_binary().data(), mFlat.data(), mFlat.size() * sizeof(double));
        return true;
    }

    bool pointNumber(double &v)
    {
        skipSpace();
        if (!countValue())
            return false;
        json n;
        if (!number(n))
            return false;
        v = n.get<double>(); // integers converted as projectdom does: static_cast<double>
        return true;
    }

    // JSON's number grammar, typed as nlohmann types it: unsigned, negative integer, or double;
    // integers that overflow 64 bits are read as doubles.
    bool number(json &out)
    {
        const char *start = mP;
        const bool negative = mP < mEnd && *mP == '-';
        mP += negative;
        if (mP == mEnd || !isDigit(*mP))
            return false;
        if (*mP++ != '0')
            while (mP < mEnd && isDigit(*mP))
                ++mP;
        bool isFloat = false;
        if (mP < mEnd && *mP == '.') {
            isFloat = true;
            if (++mP == mEnd || !isDigit(*mP))
                return false;
            while (mP < mEnd && isDigit(*mP))
                ++mP;
        }
        if (mP < mEnd && (*mP == 'e' || *mP == 'E')) {
            isFloat = true;
            ++mP;
            if (mP < mEnd && (*mP == '+' || *mP == '-'))
                ++mP;
            if (mP == mEnd || !isDigit(*mP))
                return false;
            while (mP < mEnd && isDigit(*mP))
                ++mP;
        }
        if (!isFloat && integer(start, negative, out))
            return true;
        double d = 0;
        const auto [end, ec] = std::from_chars(start, mP, d);
        if (ec != std::errc() || end != mP)
            return false; // out of range: projectdom reports it with the field's path
        out = d;
        return true;
    }

    bool integer(const char *start, bool negative, json &out)
    {
        if (negative) {
            std::int64_t i = 0;
            const auto [end, ec] = std::from_chars(start, mP, i);
            if (ec != std::errc() || end != mP)
                return false;
            out = i;
        } else {
            std::uint64_t u = 0;
            const auto [end, ec] = std::from_chars(start, mP, u);
            if (ec != std::errc() || end != mP)
                return false;
            out = u;
        }
        return true;
    }

    // A string with the escapes short enough to need no code-point arithmetic; \u gives up.
    bool string(std::string &out)
    {
        ++mP; // '"'
        const char *run = mP;
        while (mP < mEnd) {
            const auto c = static_cast<unsigned char>(*mP);
            if (c == '"') {
                out.append(run, mP);
                ++mP;
                return true;
            }
            if (c < 0x20)
                return false;
            if (c == '\\') {
                out.append(run, mP);
                if (++mP == mEnd || !escape(*mP, out))
                    return false;
                run = ++mP;
            } else if (c >= 0x80) {
                const size_t n = utf8Length(reinterpret_cast<const unsigned char *>(mP),
                                            reinterpret_cast<const unsigned char *>(mEnd));
                if (n == 0)
                    return false;
                mP += n;
            } else {
                ++mP;
            }
        }
        return false;
    }

    static bool escape(char c, std::string &out)
    {
        static constexpr char kFrom[] = "\"\\/bfnrt", kTo[] = "\"\\/\b\f\n\r\t";
        const char *at = std::strchr(kFrom, c);
        if (c == '\0' || !at)
            return false;
        out += kTo[at - kFrom];
        return true;
    }

    bool countValue() { return ++mValues <= mMaxValues; }

    const char *mP;
    const char *mEnd;
    std::vector<double> mFlat;
    long long mValues = 0;
    const long long mMaxValues;
};

} // namespace

std::optional<json> parseFast(std::string_view text, long long maxValues)
{
    if (static_cast<long long>(text.size()) > jsonlimits::kMaxTextBytes)
        return std::nullopt;
    json root;
    try {
        if (Parser(text, maxValues).document(root))
            return root;
    } catch (const std::exception &) {
        // bad_alloc and the like: let the reference parser decide what to report
    }
    return std::nullopt;
}

} // namespace linea::projectjson
