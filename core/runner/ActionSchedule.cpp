#include "ActionSchedule.h"

#include <algorithm>

namespace telar {

void ActionSchedule::at(double t, const QString& id, bool on) {
    auto pos = std::upper_bound(scheduled_.begin(), scheduled_.end(), t,
                                [](double v, const Scheduled& e) { return v < e.time; });
    scheduled_.insert(pos, Scheduled{t, {id, on}});
}

void ActionSchedule::now(const QString& id, bool on) {
    queue_.push_back({id, on});
}

std::vector<ActionSchedule::Action> ActionSchedule::take(double t, double eps) {
    std::vector<Action> out;
    for (Scheduled& s : scheduled_)
        if (!s.fired && s.time <= t + eps) {
            s.fired = true;
            out.push_back(s.action);
        }
    out.insert(out.end(), queue_.begin(), queue_.end());
    queue_.clear();
    return out;
}

void ActionSchedule::rearm() {
    queue_.clear();
    for (Scheduled& s : scheduled_)
        s.fired = false;
}

void ActionSchedule::clear() {
    queue_.clear();
    scheduled_.clear();
}

std::size_t ActionSchedule::pending() const {
    return static_cast<std::size_t>(std::count_if(scheduled_.begin(), scheduled_.end(),
                                                  [](const Scheduled& s) { return !s.fired; }));
}

} // namespace telar
