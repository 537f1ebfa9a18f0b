#pragma once
// Action scheduling, a part of the runner: actions queued for the next step (a key press)
// and actions due at a simulated time (telar-cli --action T:ID), handed out in order when a
// step starts.
#include <QString>

#include <vector>

namespace telar {

class ActionSchedule {
public:
    struct Action {
        QString id;
        bool on = true;
    };

    /// Fires before the first step that starts at or after t (t >= 0); actions at the same
    /// time fire in the order they were given.
    void at(double t, const QString& id, bool on);
    /// Fires before the next step.
    void now(const QString& id, bool on);
    /// The actions to fire before the step starting at time t: the scheduled ones due by
    /// t + eps (each once), then the queued ones; the queue is emptied.
    std::vector<Action> take(double t, double eps);
    /// After a rebuild (time back to 0): the scheduled actions fire again, the queue is dropped.
    void rearm();
    /// Forgets everything (a new scene).
    void clear();
    /// Scheduled actions not fired yet.
    std::size_t pending() const;

private:
    struct Scheduled {
        double time;
        Action action;
        bool fired = false;
    };
    std::vector<Scheduled> scheduled_; ///< sorted by time, stable
    std::vector<Action> queue_;
};

} // namespace telar
