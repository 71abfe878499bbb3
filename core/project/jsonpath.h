#pragma once
// Internal to project/: JSON paths for error messages ("keyframes[2].strokes[0].points[5]").

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace linea::jsonpath {

/** ".name" for identifier-like keys, ["odd key"] otherwise; `first` drops the leading dot. */
std::string member(std::string_view key, bool first = false);

/** "[i]". */
std::string index(std::size_t i);

/** A double in the fewest digits that read back exactly (std::to_chars); "-0.0" for -0. */
std::string number(double v);
/** The same, appended to out without a temporary string (the writer prints a million of them). */
void appendNumber(std::string &out, double v);

/**
 * Thrown by the readers and checks of project/ to abandon a document at its first problem, and
 * caught by the public function that started the walk: it keeps each field check to one line.
 * It never leaves core.
 */
struct FieldError {
    std::string message;
};
[[noreturn]] void fail(const std::string &path, std::string_view what);

/**
 * A path built on the stack while walking a document; turned into a string only when a message
 * needs it, so that reading a million points allocates no path strings.
 */
class Path
{
public:
    Path() = default;
    Path(const Path &parent, std::string_view key) : mParent(&parent), mKey(key) {}
    Path(const Path &parent, std::size_t index) : mParent(&parent), mIndex(index), mIsIndex(true) {}

    Path operator[](std::string_view key) const { return Path(*this, key); }
    Path operator[](std::size_t i) const { return Path(*this, i); }
    std::string str() const;

private:
    const Path *mParent = nullptr;
    std::string_view mKey;
    std::size_t mIndex = 0;
    bool mIsIndex = false;
};

/**
 * The path of the number at which a parse stopped with "number overflow" (1e999): the DOM
 * parser reports only a byte offset, so the document is re-read with a SAX handler that tracks
 * where it is. Returns the path of the innermost container and, for arrays, the element index.
 */
struct Location {
    std::string containerPath;
    std::optional<std::size_t> arrayIndex;
    std::string key; ///< the member key when the container is an object
};
std::optional<Location> locateNumberOverflow(std::string_view text);

} // namespace linea::jsonpath
