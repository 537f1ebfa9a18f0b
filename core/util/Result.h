#pragma once
// The result of an operation that can fail: a value, or a message naming what is wrong and
// where ("flag.telar:12: simulation.dt: 0 is out of range (seconds, 1e-06 to 0.1)"), already
// translated. Core's interfaces return it (Status when there is no value) instead of
// bool + QString*; exceptions stay at the plugin boundary (a plugin's build() may throw, the
// runner catches).
#include <QString>

#include <optional>
#include <utility>
#include <variant>

namespace telar {

/// A located, translatable message (the whole line shown to the user), and what kind of
/// failure it is: callers choose an exit code or a dialog by the kind, never by the text.
struct Failure {
    enum class Kind {
        Invalid,   ///< the input is wrong (a value out of range, a damaged file)
        Io,        ///< the OS refused (a file could not be read or written)
        Cancelled, ///< the user or a signal stopped it; the message may be empty
    };
    QString message;
    Kind kind = Kind::Invalid;

    static Failure io(QString message) { return {std::move(message), Kind::Io}; }
    static Failure cancelled(QString message = {}) { return {std::move(message), Kind::Cancelled}; }
    /// The same failure with `location` before its message: "flag.telar:12" + ": " + message.
    Failure at(const QString& location) const {
        return {location + QStringLiteral(": ") + message, kind};
    }
};

namespace detail {
/// What Result<T> and Result<void> say alike about their failure, from their ok() and
/// failure().
template <class R> class FailureQueries {
public:
    /// The message; empty when ok().
    QString error() const { return self().ok() ? QString() : self().failure().message; }
    /// True when it failed for an OS reason (Failure::Kind::Io).
    bool ioError() const { return !self().ok() && self().failure().kind == Failure::Kind::Io; }
    /// True when it was cancelled (Failure::Kind::Cancelled).
    bool cancelled() const {
        return !self().ok() && self().failure().kind == Failure::Kind::Cancelled;
    }
    /// For callers still on the bool + QString* convention.
    bool into(QString* message) const {
        if (!self().ok() && message)
            *message = self().failure().message;
        return self().ok();
    }

private:
    const R& self() const { return static_cast<const R&>(*this); }
};
} // namespace detail

template <class T> class [[nodiscard]] Result : public detail::FailureQueries<Result<T>> {
public:
    Result(T value) : v_(std::move(value)) {} // NOLINT: implicit, like std::expected
    Result(Failure f) : v_(std::move(f)) {}   // NOLINT
    static Result failure(QString message) { return Result(Failure{std::move(message)}); }

    bool ok() const { return v_.index() == 0; }
    explicit operator bool() const { return ok(); }
    const T& value() const& { return std::get<0>(v_); }
    T& value() & { return std::get<0>(v_); }
    T&& value() && { return std::get<0>(std::move(v_)); }
    const T& operator*() const { return value(); }
    const T* operator->() const { return &value(); }
    T* operator->() { return &value(); }
    /// The failure (only when !ok()), e.g. to pass it on as another Result's.
    const Failure& failure() const { return std::get<1>(v_); }

private:
    std::variant<T, Failure> v_;
};

/// Success without a value, or a Failure.
template <> class [[nodiscard]] Result<void> : public detail::FailureQueries<Result<void>> {
public:
    Result() = default;
    Result(Failure f) : f_(std::move(f)) {} // NOLINT: implicit, like std::expected
    static Result success() { return {}; }
    static Result failure(QString message) { return Result(Failure{std::move(message)}); }

    bool ok() const { return !f_.has_value(); }
    explicit operator bool() const { return ok(); }
    /// The failure (only when !ok()).
    const Failure& failure() const { return *f_; }

private:
    std::optional<Failure> f_;
};

/// The result of an operation that gives no value.
using Status = Result<void>;

} // namespace telar
