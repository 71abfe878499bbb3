#include "project/jsonpath.h"

#include <nlohmann/json.hpp>

#include <cctype>
#include <charconv>
#include <cmath>
#include <vector>

namespace linea::jsonpath {

namespace {

bool isIdentifier(std::string_view key)
{
    if (key.empty() || std::isdigit(static_cast<unsigned char>(key[0])))
        return false;
    for (char c : key)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_')
            return false;
    return true;
}

} // namespace

std::string member(std::string_view key, bool first)
{
    if (isIdentifier(key))
        return (first ? "" : ".") + std::string(key);
    return "[" +
           nlohmann::json(std::string(key)).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) +
           "]";
}

std::string index(std::size_t i)
{
    return "[" + std::to_string(i) + "]";
}

void appendNumber(std::string &out, double v)
{
    // "-0" would read back as the integer 0 and lose its sign.
    if (v == 0 && std::signbit(v)) {
        out += "-0.0";
        return;
    }
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
    out.append(buffer, end);
}

std::string number(double v)
{
    std::string out;
    appendNumber(out, v);
    return out;
}

void fail(const std::string &path, std::string_view what)
{
    throw FieldError{path.empty() ? std::string(what) : path + ": " + std::string(what)};
}

std::string Path::str() const
{
    if (!mParent)
        return {};
    const std::string head = mParent->str();
    return head + (mIsIndex ? index(mIndex) : member(mKey, head.empty()));
}

namespace {

using json = nlohmann::json;

// Tracks the container stack while the SAX parser walks the document.
class Locator : public nlohmann::json_sax<json>
{
public:
    struct Level {
        bool isArray = false;
        std::size_t next = 0; // arrays: index of the next element
        std::string key;      // objects: the current key
    };
    std::vector<Level> stack;
    bool overflowed = false;

    bool null() override { return value(); }
    bool boolean(bool) override { return value(); }
    bool number_integer(number_integer_t) override { return value(); }
    bool number_unsigned(number_unsigned_t) override { return value(); }
    bool number_float(number_float_t, const string_t &) override { return value(); }
    bool string(string_t &) override { return value(); }
    bool binary(binary_t &) override { return value(); }
    bool start_object(std::size_t) override { return open(false); }
    bool key(string_t &k) override
    {
        stack.back().key = k;
        return true;
    }
    bool end_object() override { return close(); }
    bool start_array(std::size_t) override { return open(true); }
    bool end_array() override { return close(); }
    bool parse_error(std::size_t, const std::string &, const nlohmann::detail::exception &e) override
    {
        overflowed = e.id == 406;
        return false;
    }

    std::string path(std::size_t depth) const
    {
        std::string p;
        for (std::size_t i = 0; i < depth; ++i) {
            const Level &l = stack[i];
            p += l.isArray ? index(l.next) : member(l.key, p.empty());
        }
        return p;
    }

private:
    bool value()
    {
        if (!stack.empty() && stack.back().isArray)
            ++stack.back().next;
        return true;
    }
    bool open(bool isArray)
    {
        stack.push_back({isArray, 0, {}});
        return true;
    }
    bool close()
    {
        stack.pop_back();
        return value();
    }
};

} // namespace

std::optional<Location> locateNumberOverflow(std::string_view text)
{
    Locator locator;
    json::sax_parse(text, &locator, json::input_format_t::json, false);
    if (!locator.overflowed || locator.stack.empty())
        return std::nullopt;
    const auto &top = locator.stack.back();
    Location loc;
    loc.containerPath = locator.path(locator.stack.size() - 1);
    if (top.isArray)
        loc.arrayIndex = top.next;
    else
        loc.key = top.key;
    return loc;
}

} // namespace linea::jsonpath
