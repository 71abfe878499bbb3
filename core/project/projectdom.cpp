#include "project/projectdom.h"

#include "project/jsonpath.h"

#include <cstring>
#include <vector>

namespace linea::projectdom {

namespace {

using json = nlohmann::json;

// nlohmann's DOM builder (json_sax_dom_parser) plus a fast path for point lists.
class Builder : public nlohmann::json_sax<json>
{
public:
    explicit Builder(json &root) : mRoot(root) {}
    std::string error;
    bool overflowed = false;

    bool null() override { return mPoints ? fallback() && null() : add(json(nullptr)); }
    bool boolean(bool v) override { return mPoints ? fallback() && boolean(v) : add(json(v)); }
    bool number_integer(number_integer_t v) override { return number(static_cast<double>(v), json(v)); }
    bool number_unsigned(number_unsigned_t v) override { return number(static_cast<double>(v), json(v)); }
    bool number_float(number_float_t v, const string_t &) override { return number(v, json(v)); }
    bool string(string_t &v) override { return mPoints ? fallback() && string(v) : add(json(std::move(v))); }
    bool binary(binary_t &v) override
    {
        return mPoints ? fallback() && binary(v) : add(json::binary(std::move(v)));
    }
    bool start_object(std::size_t) override
    {
        if (mPoints)
            return fallback() && start_object(0);
        mStack.push_back({put(json::object()), {}});
        return true;
    }
    bool key(string_t &k) override
    {
        if (mPoints)
            return fallback() && key(k);
        mElement = &(*mStack.back().value)[k];
        mStack.back().key = k;
        return true;
    }
    bool end_object() override
    {
        if (mPoints)
            return fallback() && end_object();
        mStack.pop_back();
        return true;
    }
    bool start_array(std::size_t) override
    {
        if (mPoints) {
            if (mInPoint >= 0)
                return fallback() && start_array(0);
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
    bool end_array() override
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
            return fallback() && end_array();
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

} // namespace

Expected<json> parse(std::string_view text)
{
    json root;
    Builder builder(root);
    if (json::sax_parse(text, &builder, json::input_format_t::json, true))
        return root;
    const std::string what = withoutPrefix(builder.error);
    return builder.overflowed ? overflowError(text, what) : makeError(what);
}

} // namespace linea::projectdom
