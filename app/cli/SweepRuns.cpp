#include "SweepRuns.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLocale>
#include <QSaveFile>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <optional>

namespace telar::cli {

namespace {

QByteArray readAll(const QString& path, bool* ok = nullptr) {
    QFile f(path);
    const bool opened = f.open(QIODevice::ReadOnly);
    if (ok)
        *ok = opened;
    return opened ? f.readAll() : QByteArray();
}

QJsonObject readObject(const QString& path) {
    return QJsonDocument::fromJson(readAll(path)).object();
}

QString lastLine(const QByteArray& bytes) {
    const QList<QByteArray> lines = bytes.split('\n');
    for (auto it = lines.rbegin(); it != lines.rend(); ++it)
        if (!it->trimmed().isEmpty())
            return QString::fromUtf8(it->trimmed());
    return {};
}

void flattenInto(const QString& prefix, const QJsonValue& v,
                 std::vector<std::pair<QString, QJsonValue>>* out) {
    if (v.isObject()) {
        const QJsonObject o = v.toObject();
        for (auto it = o.begin(); it != o.end(); ++it)
            flattenInto(prefix.isEmpty() ? it.key() : prefix + QLatin1Char('.') + it.key(),
                        it.value(), out);
    } else if (v.isArray()) {
        const QJsonArray a = v.toArray();
        for (int i = 0; i < a.size(); ++i)
            flattenInto(prefix + QLatin1Char('.') + QString::number(i), a[i], out);
    } else if (v.isDouble() || v.isBool() || v.isString()) {
        out->emplace_back(prefix, v);
    }
}

QString csvField(const QString& s) {
    if (!s.contains(QLatin1Char(',')) && !s.contains(QLatin1Char('"')) &&
        !s.contains(QLatin1Char('\n')))
        return s;
    QString q = s;
    q.replace(QLatin1Char('"'), QStringLiteral("\"\""));
    return QLatin1Char('"') + q + QLatin1Char('"');
}

QString cell(const QJsonValue& v) {
    if (v.isDouble())
        return QString::number(v.toDouble(), 'g', QLocale::FloatingPointShortest);
    return valueText(v);
}

const char* stateName(RunRecord::State s) {
    switch (s) {
    case RunRecord::State::Done:
        return "done";
    case RunRecord::State::Failed:
        return "failed";
    default:
        return "missing";
    }
}

} // namespace

void writeFile(const QString& path, const QByteArray& bytes) {
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit())
        throw IoError((path + QStringLiteral(": ") + f.errorString()).toStdString());
}

void writeRunFile(const QString& path, const QByteArray& bytes) {
    const QString tmp = path + QStringLiteral(".part-%1").arg(QCoreApplication::applicationPid());
    QFile f(tmp);
    const bool ok = f.open(QIODevice::WriteOnly | QIODevice::Truncate) &&
                    f.write(bytes) == bytes.size() && f.flush();
    const QString why = f.errorString();
    f.close();
    // rename(2) replaces the old file at once (QFile::rename refuses an existing target).
    if (!ok ||
        std::rename(QFile::encodeName(tmp).constData(), QFile::encodeName(path).constData()) != 0) {
        const QString err = ok ? QString::fromLocal8Bit(std::strerror(errno)) : why;
        QFile::remove(tmp);
        throw IoError((path + QStringLiteral(": ") + err).toStdString());
    }
}

QString runFolder(int index, int count) {
    const int width = std::max(3, static_cast<int>(QString::number(std::max(count - 1, 0)).size()));
    return QStringLiteral("runs/%1").arg(index, width, 10, QLatin1Char('0'));
}

std::vector<RunJob> prepareRuns(const QString& dir, const SweepSpec& spec,
                                const std::vector<RunPoint>& points,
                                const std::vector<QByteArray>& scenes) {
    std::vector<RunJob> todo;
    const int count = static_cast<int>(points.size());
    for (const RunPoint& p : points) {
        RunJob job;
        job.index = p.index;
        job.name = p.name();
        job.folder = runFolder(p.index, count);
        job.dir = QDir(dir).absoluteFilePath(job.folder);
        job.args = {QStringLiteral("run"),        QStringLiteral("scene.telar"),
                    QStringLiteral("--duration"), QString::number(spec.duration, 'g', 17),
                    QStringLiteral("--threads"),  QString::number(spec.threads),
                    QStringLiteral("--json")};
        for (const QString& a : spec.actions)
            job.args << QStringLiteral("--action") << a;
        if (spec.record)
            job.args << QStringLiteral("--record") << QStringLiteral("run.telarrec")
                     << QStringLiteral("--fps") << QString::number(spec.fps, 'g', 17);
        if (!QDir().mkpath(job.dir))
            throw IoError((job.dir + QStringLiteral(": cannot create the folder")).toStdString());

        QJsonObject values;
        for (const auto& [k, v] : p.values)
            values[k] = v;
        const QJsonObject run{{QStringLiteral("index"), p.index},
                              {QStringLiteral("name"), job.name},
                              {QStringLiteral("values"), values},
                              {QStringLiteral("args"), QJsonArray::fromStringList(job.args)}};
        const QByteArray runBytes = QJsonDocument(run).toJson(QJsonDocument::Indented);
        const QString scenePath = job.dir + QStringLiteral("/scene.telar");
        const QString runPath = job.dir + QStringLiteral("/run.json");
        const bool same = readAll(scenePath) == scenes[p.index] && readAll(runPath) == runBytes;
        const QJsonObject status = readObject(job.dir + QStringLiteral("/status.json"));
        const bool done = same && status.contains(QStringLiteral("exitCode")) &&
                          status.value(QStringLiteral("exitCode")).toInt(-1) == 0 &&
                          QFileInfo::exists(job.dir + QStringLiteral("/summary.json"));
        if (done)
            continue;
        // A run to do leaves nothing of an earlier attempt that could be mistaken for its own.
        for (const char* f : {"status.json", "summary.json", "summary.json.part", "log.txt",
                              "run.telarrec", "slurm.out"})
            QFile::remove(job.dir + QLatin1Char('/') + QLatin1String(f));
        writeRunFile(scenePath, scenes[p.index]);
        writeRunFile(runPath, runBytes);
        todo.push_back(std::move(job));
    }
    return todo;
}

void finishRun(const RunJob& job, int exitCode, double wallSeconds) {
    const QString part = job.dir + QStringLiteral("/summary.json.part");
    const QString summary = job.dir + QStringLiteral("/summary.json");
    QFile::remove(summary);
    if (QFileInfo(part).size() > 0)
        QFile::rename(part, summary);
    else
        QFile::remove(part);
    writeRunFile(job.dir + QStringLiteral("/status.json"),
                 QJsonDocument(QJsonObject{{QStringLiteral("exitCode"), exitCode},
                                           {QStringLiteral("wallSeconds"), wallSeconds}})
                         .toJson(QJsonDocument::Compact) +
                     '\n');
}

std::vector<RunRecord> collectRuns(const QString& dir, const std::vector<RunPoint>& points) {
    std::vector<RunRecord> out;
    const int count = static_cast<int>(points.size());
    for (const RunPoint& p : points) {
        RunRecord r;
        r.index = p.index;
        r.name = p.name();
        r.folder = runFolder(p.index, count);
        r.values = p.values;
        const QString d = QDir(dir).absoluteFilePath(r.folder);
        const QJsonObject status = readObject(d + QStringLiteral("/status.json"));
        r.summary = readObject(d + QStringLiteral("/summary.json"));
        r.lastLogLine = lastLine(readAll(d + QStringLiteral("/log.txt")));
        if (r.lastLogLine.isEmpty()) // a task killed before telar-cli started: the job's log
            r.lastLogLine = lastLine(readAll(d + QStringLiteral("/slurm.out")));
        if (status.contains(QStringLiteral("exitCode"))) {
            r.exitCode = status.value(QStringLiteral("exitCode")).toInt(-1);
            r.wallSeconds = status.value(QStringLiteral("wallSeconds")).toDouble();
            r.state = r.exitCode == 0 && !r.summary.isEmpty() ? RunRecord::State::Done
                                                              : RunRecord::State::Failed;
            if (r.exitCode == 0 && r.summary.isEmpty())
                r.reason = QStringLiteral("exit code 0 but no summary");
        }
        out.push_back(std::move(r));
    }
    return out;
}

std::vector<std::pair<QString, QJsonValue>> flatten(const QJsonObject& summary) {
    std::vector<std::pair<QString, QJsonValue>> out;
    for (auto it = summary.begin(); it != summary.end(); ++it)
        if (it.key() != QLatin1String("warnings") && it.key() != QLatin1String("recording"))
            flattenInto(it.key(), it.value(), &out);
    return out;
}

std::optional<double> quantity(const RunRecord& r, const QString& name) {
    QJsonValue v = r.summary;
    for (const QString& part : name.split(QLatin1Char('.'))) {
        if (v.isObject()) {
            v = v.toObject().value(part);
        } else if (v.isArray()) {
            bool ok = false;
            const int i = part.toInt(&ok);
            if (!ok || i < 0 || i >= v.toArray().size())
                return std::nullopt;
            v = v.toArray().at(i);
        } else {
            return std::nullopt;
        }
    }
    if (!v.isDouble())
        return std::nullopt;
    return v.toDouble();
}

void writeResults(const QString& dir, const SweepSpec& spec, const std::vector<RunRecord>& recs) {
    QJsonArray runs;
    // The summary columns: every path any run reported, in the order of the first run
    // reporting it (runs are in index order, so the order is the same on every call).
    QStringList columns;
    for (const RunRecord& r : recs) {
        QJsonObject values;
        for (const auto& [k, v] : r.values)
            values[k] = v;
        QJsonObject o{{QStringLiteral("index"), r.index},
                      {QStringLiteral("name"), r.name},
                      {QStringLiteral("folder"), r.folder},
                      {QStringLiteral("values"), values},
                      {QStringLiteral("state"), QLatin1String(stateName(r.state))},
                      {QStringLiteral("exitCode"), r.exitCode},
                      {QStringLiteral("wallSeconds"), r.wallSeconds}};
        if (!r.reason.isEmpty())
            o[QStringLiteral("reason")] = r.reason;
        if (r.state != RunRecord::State::Done)
            o[QStringLiteral("lastLogLine")] = r.lastLogLine;
        if (!r.summary.isEmpty())
            o[QStringLiteral("summary")] = r.summary;
        runs.append(o);
        for (const auto& [k, v] : flatten(r.summary))
            if (!columns.contains(k))
                columns << k;
    }
    writeFile(
        QDir(dir).absoluteFilePath(QStringLiteral("results.json")),
        QJsonDocument(QJsonObject{{QStringLiteral("runs"), runs}}).toJson(QJsonDocument::Indented));

    QStringList header{QStringLiteral("index"), QStringLiteral("name")};
    for (const SweepAxis& a : spec.axes)
        header << a.key;
    header << QStringLiteral("state") << QStringLiteral("exitCode") << QStringLiteral("wallSeconds")
           << columns;
    QString csv;
    for (QString& h : header)
        h = csvField(h);
    csv += header.join(QLatin1Char(',')) + QLatin1Char('\n');
    for (const RunRecord& r : recs) {
        QStringList row{QString::number(r.index), csvField(r.name)};
        for (const auto& kv : r.values)
            row << csvField(cell(kv.second));
        row << QLatin1String(stateName(r.state)) << QString::number(r.exitCode)
            << QString::number(r.wallSeconds, 'g', 6);
        const auto flat = flatten(r.summary);
        for (const QString& c : columns) {
            auto it = std::find_if(flat.begin(), flat.end(),
                                   [&](const auto& kv) { return kv.first == c; });
            row << (it == flat.end() ? QString() : csvField(cell(it->second)));
        }
        csv += row.join(QLatin1Char(',')) + QLatin1Char('\n');
    }
    writeFile(QDir(dir).absoluteFilePath(QStringLiteral("results.csv")), csv.toUtf8());
}

} // namespace telar::cli
