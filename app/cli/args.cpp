#include "cli/args.h"

#include <algorithm>

namespace linea::cli {

namespace {
bool contains(const std::vector<std::string> &v, const std::string &s)
{
    return std::find(v.begin(), v.end(), s) != v.end();
}
} // namespace

Args::Args(std::vector<std::string> valueOptions, std::vector<std::string> flags)
    : mValueOptions(std::move(valueOptions)), mFlags(std::move(flags))
{
    mFlags.push_back("--help");
    mFlags.push_back("-h");
}

bool Args::parse(const std::vector<std::string> &args)
{
    for (size_t i = 0; i < args.size(); ++i) {
        std::string a = args[i];
        if (a.size() < 2 || a[0] != '-' || a == "--") {
            if (a == "--") {
                for (++i; i < args.size(); ++i)
                    mPositionals.push_back(args[i]);
                break;
            }
            mPositionals.push_back(a);
            continue;
        }
        std::optional<std::string> inlineValue;
        if (auto eq = a.find('='); a.rfind("--", 0) == 0 && eq != std::string::npos) {
            inlineValue = a.substr(eq + 1);
            a = a.substr(0, eq);
        }
        if (contains(mFlags, a) && !inlineValue) {
            mSeenFlags.push_back(a);
        } else if (contains(mValueOptions, a)) {
            if (!inlineValue) {
                if (i + 1 >= args.size()) {
                    mError = "option " + a + " needs a value";
                    return false;
                }
                inlineValue = args[++i];
            }
            mValues[a] = *inlineValue;
        } else {
            mError = "unknown option " + a + " (see --help)";
            return false;
        }
    }
    return true;
}

bool Args::has(const std::string &name) const
{
    return contains(mSeenFlags, name) || mValues.count(name) > 0;
}

std::optional<std::string> Args::value(const std::string &name) const
{
    auto it = mValues.find(name);
    if (it == mValues.end())
        return std::nullopt;
    return it->second;
}

} // namespace linea::cli
