#pragma once
// The result of an operation that can fail: a value, or a message naming what is wrong and
// where ("flag.telar:12: simulation.dt: 0 is out of range (seconds, 1e-06 to 0.1)"), already
// translated. Core's newer interfaces return it instead of bool + QString*; exceptions stay
// at the plugin boundary (a plugin's build() may throw, the runner catches).
#include <QString>

#include <utility>
#include <variant>

namespace telar {

/// A located, translatable message (the whole line shown to the user).
struct Failure {
    QString message;
};

template <class T>
class [[nodiscard]] Result {
public:
    Result(T value) : v_(std::move(value)) {} // NOLINT: implicit, like std::expected
    Result(Failure f) : v_(std::move(f)) {}   // NOLINT
    static Result failure(QString message) { return Result(Failure{std::move(message)}); }

    bool ok() const { return v_.index() == 0; }
    explicit operator bool() const { return ok(); }
    const T& value() const { return std::get<0>(v_); }
    T& value() { return std::get<0>(v_); }
    const T& operator*() const { return value(); }
    const T* operator->() const { return &value(); }
    /// The message; empty when ok().
    QString error() const { return ok() ? QString() : std::get<1>(v_).message; }

    /// For callers still on the bool + QString* convention.
    bool into(QString* error) const {
        if (!ok() && error)
            *error = std::get<1>(v_).message;
        return ok();
    }

private:
    std::variant<T, Failure> v_;
};

} // namespace telar
