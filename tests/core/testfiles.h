#pragma once
// Reading a test's input or output file whole.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace linea::test {

/** The file's bytes, or "" when it cannot be read. */
inline std::string slurp(const std::filesystem::path &path)
{
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

} // namespace linea::test
