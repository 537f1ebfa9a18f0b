// The local executor (a process pool) and the progress display shared with Slurm.
#include "SweepExecutor.h"

#include <QElapsedTimer>
#include <QEventLoop>
#include <QProcess>
#include <QTimer>

#include <cstdio>
#include <iostream>
#include <memory>

namespace telar::cli {

namespace {
std::string clock(double seconds) {
    const long s = static_cast<long>(seconds + 0.5);
    char buf[32];
    if (s >= 3600)
        std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
    else
        std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
    return buf;
}
} // namespace

SweepProgress::SweepProgress(int total, int alreadyDone, bool terminal)
    : total_(total), done_(alreadyDone), terminal_(terminal),
      start_(std::chrono::steady_clock::now()) {}

void SweepProgress::finished(const RunJob& job, int exitCode, double wallSeconds) {
    ++done_;
    ++finishedHere_;
    if (exitCode != 0)
        ++failed_;
    if (!terminal_) {
        std::cerr << "sweep: [" << done_ << "/" << total_ << "] " << job.folder.toStdString() << " "
                  << (exitCode == 0 ? "done" : "FAILED")
                  << (exitCode == 0  ? std::string()
                      : exitCode < 0 ? std::string(" (no status)")
                                     : " (exit code " + std::to_string(exitCode) + ")")
                  << " in " << QString::number(wallSeconds, 'f', 2).toStdString() << " s  "
                  << job.name.toStdString() << "\n";
        return;
    }
    draw();
}

void SweepProgress::setActive(int running, int pending) {
    if (running == running_ && pending == pending_)
        return;
    running_ = running;
    pending_ = pending;
    if (terminal_)
        draw();
}

void SweepProgress::tick() {
    if (terminal_)
        draw();
}

void SweepProgress::draw() {
    const int width = 30;
    const int filled = total_ > 0 ? done_ * width / total_ : width;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::string line = "\r[" + std::string(filled, '#') + std::string(width - filled, '.') + "] " +
                       std::to_string(done_) + "/" + std::to_string(total_);
    if (failed_)
        line += ", " + std::to_string(failed_) + " failed";
    line += ", " + std::to_string(running_) + " running";
    if (pending_)
        line += ", " + std::to_string(pending_) + " pending";
    line += "  " + clock(elapsed);
    if (finishedHere_ > 0 && done_ < total_)
        line += ", ~" + clock(elapsed / finishedHere_ * (total_ - done_)) + " left";
    line += "\033[K"; // clear what a longer previous line left
    std::cerr << line << std::flush;
}

void SweepProgress::done() {
    if (terminal_) {
        draw();
        std::cerr << "\n";
    }
}

void runLocal(const std::vector<RunJob>& jobs, const LocalOptions& o, SweepProgress& progress) {
    QEventLoop loop;
    std::size_t next = 0;
    int running = 0;
    std::function<void()> startNext;
    startNext = [&] {
        while (running < o.jobs && next < jobs.size()) {
            const RunJob& job = jobs[next++];
            auto* p = new QProcess(&loop);
            auto timer = std::make_shared<QElapsedTimer>();
            p->setWorkingDirectory(job.dir);
            p->setStandardOutputFile(job.dir + QStringLiteral("/summary.json.part"));
            p->setStandardErrorFile(job.dir + QStringLiteral("/log.txt"));
            p->setStandardInputFile(QProcess::nullDevice());
            ++running;
            // finished and errorOccurred(FailedToStart) are exclusive: each ends the run once.
            QObject::connect(p, &QProcess::finished, &loop,
                             [&, p, timer, job](int code, QProcess::ExitStatus st) {
                                 const double wall = timer->nsecsElapsed() * 1e-9;
                                 // A crash or a kill has no exit code: 128 + signal is what a
                                 // shell (and the Slurm task script) reports; QProcess hides the
                                 // signal, so -1 stands for it.
                                 const int exitCode = st == QProcess::NormalExit ? code : -1;
                                 finishRun(job, exitCode, wall);
                                 progress.finished(job, exitCode, wall);
                                 --running;
                                 p->deleteLater();
                                 startNext();
                             });
            QObject::connect(
                p, &QProcess::errorOccurred, &loop, [&, p, job](QProcess::ProcessError e) {
                    if (e != QProcess::FailedToStart)
                        return;
                    writeRunFile(job.dir + QStringLiteral("/log.txt"),
                                 ("cannot start " + o.program + ": " + p->errorString()).toUtf8() +
                                     '\n');
                    finishRun(job, 127, 0.0);
                    progress.finished(job, 127, 0.0);
                    --running;
                    p->deleteLater();
                    startNext();
                });
            timer->start();
            p->start(o.program, job.args);
        }
        progress.setActive(running, 0);
        if (running == 0 && next >= jobs.size())
            loop.quit();
    };
    QTimer ticker;
    QObject::connect(&ticker, &QTimer::timeout, &loop, [&] { progress.tick(); });
    ticker.start(500);
    QTimer::singleShot(0, &loop, startNext);
    if (!jobs.empty())
        loop.exec();
}

} // namespace telar::cli
