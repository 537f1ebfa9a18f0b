#pragma once
// The x of a plotted run: shared by the option check (telar-cli) and the drawing
// (telar-sweep-plot).
#include <QJsonValue>

#include <optional>

namespace telar::cli {
/// A number as is, a vector (a list, or "6,0,0" text) by its length; nullopt otherwise.
std::optional<double> plotXValue(const QJsonValue& v);
} // namespace telar::cli
