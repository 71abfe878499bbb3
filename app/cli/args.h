#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace linea::cli {

/**
 * Minimal GNU-style argument parsing: "--name value", "--name=value", "-o value", flags and
 * positionals. Options are declared up front so an unknown one is a clear error.
 */
class Args
{
public:
    /** valueOptions take a value ("--fps", "-o"); flags do not ("--json", "--help"). */
    Args(std::vector<std::string> valueOptions, std::vector<std::string> flags);

    /** Parses args (the command's arguments, without the program and command names). */
    bool parse(const std::vector<std::string> &args);
    const std::string &error() const { return mError; }

    bool has(const std::string &name) const;
    std::optional<std::string> value(const std::string &name) const;
    const std::vector<std::string> &positionals() const { return mPositionals; }

private:
    std::vector<std::string> mValueOptions, mFlags;
    std::map<std::string, std::string> mValues;
    std::vector<std::string> mSeenFlags;
    std::vector<std::string> mPositionals;
    std::string mError;
};

} // namespace linea::cli
