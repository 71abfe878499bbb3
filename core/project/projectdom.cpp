#include "project/projectdom.h"

#include "project/jsonlimits.h"
#include "project/jsonpath.h"

#include <cstdint>
#include <cstring>
#include <vector>

namespace linea::projectdom {

namespace {

using json = nlohmann::json;

// nlohmann's DOM builder (json_sax_dom_parser) plus a fast path for point lists.
class Builder : public nlohmann::json_sax<json>
{
public:
    Builder(json &root, long long maxValues) : mRoot(root), mMaxValues(maxValues) {}
    std::string error;
    bool overflowed = false;
    bool tooDeep = false;  ///< stopped at the nesting limit (no parse_error call then)
    bool tooLarge = false; ///< stopped at the value limit

    // Every value counts towards the size limit once, whichever path below it takes.
    bool null() override { return count() && (mPoints ? fallback() && add(json(nullptr)) : add(json(nullptr))); }
    bool boolean(bool v) override { return count() && (mPoints ? fallback() && add(json(v)) : add(json(v))); }
    bool number_integer(number_integer_t v) override
    {
        return count() && number(static_cast<double>(v), json(v));
    }
    bool number_unsigned(number_unsigned_t v) override
    {
        return count() && number(static_cast<double>(v), json(v));
    }
    bool number_float(number_float_t v, const string_t &) override { return count() && number(v, json(v)); }
    bool string(string_t &v) override
    {
        return count() && (mPoints ? fallback() && add(json(std::move(v))) : add(json(std::move(v))));
    }
    bool binary(binary_t &v) override
    {
        return count() && (mPoints ? fallback() && add(json::binary(std::move(v))) : add(json::binary(std::move(v))));
    }
    // Every container counts towards the nesting limit, the point lists' pairs included.
    bool start_object(std::size_t) override { return count() && enter() && startObject(); }
    bool start_array(std::size_t) override { return count() && enter() && startArray(); }
    bool end_object() override
    {
        --mDepth;
        return endObject();
    }
    bool end_array() override
    {
        --mDepth;
        return endArray();
    }
    bool key(string_t &k) override
    {
        if (mPoints)
            return fallback() && key(k);
        mElement = &(*mStack.back().value)[k];
        mStack.back().key = k;
        return true;
    }
    bool endObject()
    {
        if (mPoints)
            return fallback() && endObject();
        mStack.pop_back();
        return true;
    }
    bool startArray()
    {
        if (mPoints) {
            if (mInPoint >= 0)
                return fallback() && startArray();
            mInPoint = 0;
            return true;
        }
        if (atStrokePoints()) {
            mPoints = true;
            mInPoint = -1;
            mFlat.clear();
            return true;
        }
        mStack.push_back({put(json::array()), {}});
        return true;
    }
    bool endArray()
    {
        if (!mPoints) {
            mStack.pop_back();
            return true;
        }
        if (mInPoint == 2) {
            mInPoint = -1;
            return true;
        }
        if (mInPoint >= 0)
            return fallback() && endArray();
        json packed = json::binary(json::binary_t::container_type(mFlat.size() * sizeof(double)));
        if (!mFlat.empty())
            std::memcpy(packed.get_binary().data(), mFlat.data(), mFlat.size() * sizeof(double));
        mPoints = false;
        put(std::move(packed));
        return true;
    }
    bool parse_error(std::size_t, const std::string &, const nlohmann::detail::exception &e) override
    {
        overflowed = e.id == 406;
        error = e.what();
        return false;
    }

private:
    bool count()
    {
        if (++mValues <= mMaxValues)
            return true;
        tooLarge = true;
        return false;
    }
    bool enter()
    {
        if (++mDepth <= jsonlimits::kMaxNesting)
            return true;
        tooDeep = true;
        return false;
    }
    bool startObject()
    {
        if (mPoints)
            return fallback() && startObject();
        mStack.push_back({put(json::object()), {}});
        return true;
    }

    struct Level {
        json *value;
        std::string key; // objects: the member being read
    };

    bool add(json &&v)
    {
        put(std::move(v));
        return true;
    }

    json *put(json &&v)
    {
        if (mStack.empty()) {
            mRoot = std::move(v);
            return &mRoot;
        }
        json &top = *mStack.back().value;
        if (top.is_array()) {
            top.get_ref<json::array_t &>().push_back(std::move(v));
            return &top.get_ref<json::array_t &>().back();
        }
        *mElement = std::move(v);
        return mElement;
    }

    bool number(double asDouble, json &&v)
    {
        if (!mPoints)
            return add(std::move(v));
        if (mInPoint == 0 || mInPoint == 1) {
            mFlat.push_back(asDouble);
            mCurrent[mInPoint++] = std::move(v); // as written, in case the point turns out bad
            return true;
        }
        return fallback() && add(std::move(v));
    }

    // root{keyframes}[i]{strokes}[j]{points}: the only arrays packed.
    bool atStrokePoints() const
    {
        return mStack.size() == 5 && mStack[4].key == "points" && mStack[4].value->is_object() &&
               mStack[2].key == "strokes" && mStack[0].key == "keyframes" && mStack[1].value->is_array() &&
               mStack[3].value->is_array();
    }

    // The point list is not a list of pairs: rebuild what was read as plain JSON and carry on
    // without the fast path, so that the reader sees exactly what the file holds.
    bool fallback()
    {
        mPoints = false;
        json *list = put(json::array());
        mStack.push_back({list, {}});
        const size_t whole = mInPoint >= 0 ? mFlat.size() - static_cast<size_t>(mInPoint) : mFlat.size();
        for (size_t i = 0; i < whole; i += 2)
            list->push_back(json::array({mFlat[i], mFlat[i + 1]}));
        if (mInPoint >= 0) {
            json *partial = put(json::array());
            for (int i = 0; i < mInPoint; ++i)
                partial->push_back(std::move(mCurrent[i]));
            mStack.push_back({partial, {}});
        }
        return true;
    }

    json &mRoot;
    std::vector<Level> mStack;
    json *mElement = nullptr;
    bool mPoints = false;
    int mInPoint = -1; // in a point list: -1 between points, else numbers read of the current one
    std::vector<double> mFlat;
    json mCurrent[2];
    int mDepth = 0;
    long long mValues = 0;
    const long long mMaxValues;
};

// nlohmann's messages start with "[json.exception.parse_error.101] "; users need the rest.
std::string withoutPrefix(std::string what)
{
    if (const auto close = what.find("] ");
        what.rfind("[json.exception.", 0) == 0 && close != std::string::npos)
        what = what.substr(close + 2);
    return what;
}

// The parser reports 1e999 with only a byte offset; find the field it belongs to.
Error overflowError(std::string_view text, const std::string &what)
{
    const auto loc = jsonpath::locateNumberOverflow(text);
    const auto quote = what.find('\'');
    if (!loc || quote == std::string::npos)
        return makeError(what);
    const std::string token = what.substr(quote + 1, what.rfind('\'') - quote - 1);
    const std::string why = " (" + token + " does not fit a double)";
    if (loc->arrayIndex)
        return makeError(loc->containerPath + ": expected a finite number at " +
                         jsonpath::index(*loc->arrayIndex) + why);
    const std::string path = loc->containerPath + jsonpath::member(loc->key, loc->containerPath.empty());
    return makeError(path + ": expected a finite number" + why);
}

// Where the first container past the limit opens, as nlohmann words positions.
Error nestingError(std::string_view text)
{
    int depth = 0;
    size_t line = 1, lineStart = 0;
    bool inString = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            i += c == '\\'; // an escaped character never ends the string
            inString = c != '"';
        } else if (c == '"') {
            inString = true;
        } else if (c == '\n') {
            ++line;
            lineStart = i + 1;
        } else if (c == '[' || c == '{') {
            if (++depth > jsonlimits::kMaxNesting)
                return makeError("parse error at line " + std::to_string(line) + ", column " +
                                 std::to_string(i - lineStart + 1) + ": arrays and objects nested deeper than " +
                                 std::to_string(jsonlimits::kMaxNesting) + " levels; a Linea project nests 7");
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return makeError("arrays and objects nested deeper than " + std::to_string(jsonlimits::kMaxNesting) +
                     " levels");
}

} // namespace

Status checkSize(std::uint64_t bytes)
{
    if (bytes <= static_cast<std::uint64_t>(jsonlimits::kMaxTextBytes))
        return {};
    return makeError("too large: " + std::to_string(bytes >> 20) + " MB; Linea reads project files up to " +
                     std::to_string(jsonlimits::kMaxTextBytes >> 20) + " MB");
}

Expected<json> parse(std::string_view text, long long maxValues)
{
    if (Status size = checkSize(text.size()); !size)
        return size.error();
    json root;
    Builder builder(root, maxValues);
    if (json::sax_parse(text, &builder, json::input_format_t::json, true))
        return root;
    if (builder.tooDeep)
        return nestingError(text);
    if (builder.tooLarge)
        return makeError("too large: more than " + std::to_string(maxValues) +
                         " JSON values (numbers, strings, arrays, objects); Linea reads projects up to that, "
                         "about 100,000 keyframes with a pose each");
    const std::string what = withoutPrefix(builder.error);
    return builder.overflowed ? overflowError(text, what) : makeError(what);
}

} // namespace linea::projectdom
