#pragma once
// Running telar-cli from a test: one child process with the test plugins, its exit code and
// output. Shared by the CLI, reliability and sweep tests.
#include <QByteArray>
#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QProcessEnvironment>
#include <QStringList>

#include <functional>

namespace telar::test {

struct CliRun {
    int code = -1; ///< exit code; -1 when it timed out (killed), -2 when it crashed
    QByteArray out, err;
    qint64 ms = 0; ///< wall time of the run
    QJsonObject json() const { return QJsonDocument::fromJson(out).object(); }
    QString outText() const { return QString::fromUtf8(out); }
    QString errText() const { return QString::fromUtf8(err); }
};

struct CliOptions {
    int timeoutMs = 120000;
    /// More environment variables for the child, "NAME=VALUE" each.
    QStringList env;
    /// Runs in the child before exec (e.g. setrlimit); must be async-signal-safe.
    std::function<void()> childSetup;
};

/// telar-cli `args` with TELAR_PLUGIN_PATH set to the test plugins.
inline CliRun runCli(const QStringList& args, const CliOptions& o = {}) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("TELAR_PLUGIN_PATH"), QStringLiteral(TELAR_TEST_PLUGIN_DIR));
    for (const QString& kv : o.env)
        env.insert(kv.section(QLatin1Char('='), 0, 0), kv.section(QLatin1Char('='), 1));
    p.setProcessEnvironment(env);
    if (o.childSetup)
        p.setChildProcessModifier(o.childSetup);
    QElapsedTimer clock;
    clock.start();
    p.start(QStringLiteral(TELAR_CLI_PATH), args);
    CliRun r;
    if (!p.waitForFinished(o.timeoutMs)) {
        p.kill();
        p.waitForFinished();
        return r;
    }
    r.ms = clock.elapsed();
    r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

} // namespace telar::test
