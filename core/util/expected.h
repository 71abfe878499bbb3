#pragma once
// util/: small value types shared by every part of core (errors as values).

#include <string>
#include <utility>
#include <variant>

namespace linea {

/** An error a user can act on: the message names the problem and, where it can, the fix. */
struct Error {
    std::string message;
};

/** Either a value or an Error. Core never throws across its boundary; it returns one of these. */
template <typename T>
class Expected
{
public:
    Expected(T value) : mData(std::move(value)) {}
    Expected(Error error) : mData(std::move(error)) {}

    bool ok() const { return mData.index() == 0; }
    explicit operator bool() const { return ok(); }

    T &value() & { return std::get<0>(mData); }
    const T &value() const & { return std::get<0>(mData); }
    T &&value() && { return std::get<0>(std::move(mData)); }
    T *operator->() { return &value(); }
    const T *operator->() const { return &value(); }
    T &operator*() & { return value(); }
    const T &operator*() const & { return value(); }

    const Error &error() const { return std::get<1>(mData); }
    const std::string &message() const { return error().message; }

private:
    std::variant<T, Error> mData;
};

/** Success or an Error, for operations that produce no value. */
template <>
class Expected<void>
{
public:
    Expected() = default;
    Expected(Error error) : mError(std::move(error)), mOk(false) {}

    bool ok() const { return mOk; }
    explicit operator bool() const { return mOk; }
    const Error &error() const { return mError; }
    const std::string &message() const { return mError.message; }

private:
    Error mError;
    bool mOk = true;
};

using Status = Expected<void>;

inline Error makeError(std::string message) { return Error{std::move(message)}; }

} // namespace linea
