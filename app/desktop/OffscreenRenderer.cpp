#include "OffscreenRenderer.h"

#include "Viewport.h"

#include "io/SafeFile.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>

#include <memory>
#include <optional>

namespace telar::desktop {

OffscreenRenderer::OffscreenRenderer(SceneInfoPtr scene, QSize size)
    : view_(std::make_unique<Viewport>()) {
    view_->setWindowTitle(QStringLiteral("telar"));
    view_->resize(size.isValid() ? size : QSize(960, 600));
    view_->setAlwaysRender(true);
    view_->setScene(std::move(scene), true);
    view_->show();
}

OffscreenRenderer::~OffscreenRenderer() = default;

QString savePng(const QImage& image, const QString& path) {
    QString why;
    SafeFile::Temporary t = SafeFile::createTemporary(path, &why);
    if (!t)
        return why;
    if (!image.save(t.file.get(), "PNG")) {
        why = SafeFile::writeError(*t.file, path);
        t.discard();
        return why;
    }
    t.file->close();
    if (!SafeFile::replace(t.path, path, &why)) {
        t.discard();
        return why;
    }
    t.file.reset();
    return {};
}

QStringList OffscreenRenderer::settle(int timeoutMs) {
    QElapsedTimer clock;
    clock.start();
    while (!view_->texturesSettled() && clock.elapsed() < timeoutMs)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    QStringList failed;
    view_->texturesSettled(&failed);
    return failed;
}

QImage OffscreenRenderer::render(const FramePtr& frame, int timeoutMs) {
    view_->setFrame(frame);
    // A capture requested now can predate the upload of the new buffers: the second one
    // shows the frame (the first render also waits for the textures, as GrabSession does).
    const int wanted = first_ ? 3 : 2;
    first_ = false;
    QElapsedTimer clock;
    clock.start();
    // Shared with the capture callbacks: one may still arrive after a timeout.
    struct State {
        std::optional<QImage> image;
        int captures = 0;
        bool pending = false;
    };
    auto st = std::make_shared<State>();
    while (!st->image && clock.elapsed() < timeoutMs) {
        if (!st->pending) {
            st->pending = true;
            view_->capture([st, wanted](const QImage& img) {
                st->pending = false;
                if (++st->captures >= wanted)
                    st->image = img;
            });
        }
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    }
    if (!st->image)
        return {};
    const QImage* image = &*st->image;
    return image->convertToFormat(QImage::Format_RGB32);
}

} // namespace telar::desktop
