#include "ObjMesh.h"

#include "SafeFile.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QList>

#include <algorithm>
#include <cmath>
#include <map>

namespace telar {

namespace {
QString tr(const char* s) {
    return QCoreApplication::translate("ObjMesh", s);
}
constexpr qint64 kMaxObjBytes = 64ll << 20;
} // namespace

Result<TriangleMesh> parseObjMesh(const QByteArray& bytes, const QString& name) {
    using R = Result<TriangleMesh>;
    TriangleMesh m;
    std::map<std::pair<physics::Index, physics::Index>, int> edges;
    int lineNo = 0;
    for (const QByteArray& raw : bytes.split('\n')) {
        ++lineNo;
        const QByteArray line = raw.simplified();
        if (line.isEmpty() || line.startsWith('#'))
            continue;
        const QList<QByteArray> parts = line.split(' ');
        const QString where = QStringLiteral("%1:%2").arg(name).arg(lineNo);
        if (parts[0] == "v") {
            if (parts.size() < 4)
                return R::failure(tr("%1: a vertex needs three coordinates").arg(where));
            physics::Vec3 p;
            for (int k = 0; k < 3; ++k) {
                bool ok = false;
                p[k] = parts[k + 1].toDouble(&ok);
                if (!ok || !std::isfinite(p[k]))
                    return R::failure(tr("%1: '%2' is not a finite number")
                                          .arg(where, QString::fromUtf8(parts[k + 1].left(40))));
            }
            m.vertices.push_back(p);
        } else if (parts[0] == "f") {
            if (parts.size() < 4)
                return R::failure(tr("%1: a face needs at least three corners").arg(where));
            std::vector<physics::Index> corners;
            for (qsizetype k = 1; k < parts.size(); ++k) {
                bool ok = false;
                const long long i = parts[k].split('/').value(0).toLongLong(&ok);
                const long long n = static_cast<long long>(m.vertices.size());
                const long long index = i < 0 ? n + i : i - 1;
                if (!ok || i == 0 || index < 0 || index >= n)
                    return R::failure(
                        tr("%1: corner '%2' names no vertex defined so far (there are %3)")
                            .arg(where, QString::fromUtf8(parts[k].left(40)))
                            .arg(n));
                corners.push_back(static_cast<physics::Index>(index));
            }
            for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
                const std::array<physics::Index, 3> t{corners[0], corners[k], corners[k + 1]};
                const physics::Vec3 n = (m.vertices[t[1]] - m.vertices[t[0]])
                                            .cross(m.vertices[t[2]] - m.vertices[t[0]]);
                if (!(n.norm() > 1e-18)) {
                    ++m.degenerateTriangles;
                    continue;
                }
                m.triangles.push_back(t);
                for (int e = 0; e < 3; ++e) {
                    const physics::Index a = t[e], b = t[(e + 1) % 3];
                    ++edges[{std::min(a, b), std::max(a, b)}];
                }
            }
        }
    }
    if (m.triangles.empty())
        return R::failure(
            m.degenerateTriangles > 0
                ? tr("%1: every face has zero area (%2 faces)").arg(name).arg(m.degenerateTriangles)
                : tr("%1: no faces (a mesh collider needs triangles: 'f' lines)").arg(name));
    for (const auto& [edge, count] : edges) {
        m.boundaryEdges += count == 1 ? 1 : 0;
        m.nonManifoldEdges += count > 2 ? 1 : 0;
    }
    return m;
}

Result<TriangleMesh> readObjMesh(const QString& path) {
    const Result<QByteArray> bytes = SafeFile::readAll(path, kMaxObjBytes);
    if (!bytes)
        return bytes.failure();
    const QString name = QFileInfo(path).fileName().isEmpty() ? path : QFileInfo(path).fileName();
    return parseObjMesh(*bytes, name);
}

} // namespace telar
