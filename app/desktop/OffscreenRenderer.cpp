#include "OffscreenRenderer.h"

#include "Viewport.h"

#include "io/SafeFile.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QGuiApplication>
#include <QScreen>

#include <memory>
#include <optional>

namespace telar::desktop {

OffscreenRenderer::OffscreenRenderer(SceneInfoPtr scene, QSize size)
    : view_(std::make_unique<Viewport>()) {
    // Qt 3D renders only into a shown window. Keep it out of the user's sight during an
    // export from the app: placed beyond the left edge of every screen, unmanaged (a
    // window manager would pull a managed window back on screen), never activated or
    // focused, transparent to the mouse, and below the others should it ever be seen.
    view_->setWindowFlags(Qt::Tool | Qt::X11BypassWindowManagerHint | Qt::WindowStaysOnBottomHint |
                          Qt::WindowDoesNotAcceptFocus | Qt::WindowTransparentForInput |
                          Qt::FramelessWindowHint);
    view_->setAttribute(Qt::WA_ShowWithoutActivating);
    view_->setWindowTitle(QStringLiteral("telar"));
    const QSize windowSize = size.isValid() ? size : QSize(960, 600);
    view_->resize(windowSize);
    QRect desktop;
    for (const QScreen* screen : QGuiApplication::screens())
        desktop |= screen->geometry();
    view_->move(desktop.left() - windowSize.width() - 64, desktop.top());
    view_->setAlwaysRender(true);
    view_->setScene(std::move(scene), true);
    view_->show();
}

OffscreenRenderer::~OffscreenRenderer() = default;

QString savePng(const QImage& image, const QString& path) {
    Result<SafeFile::Temporary> made = SafeFile::createTemporary(path);
    if (!made)
        return made.error();
    SafeFile::Temporary& t = made.value();
    if (!image.save(t.file.get(), "PNG")) {
        const QString why = SafeFile::writeError(*t.file, path);
        t.discard();
        return why;
    }
    t.file->close();
    if (const Status moved = SafeFile::replace(t.path, path); !moved) {
        t.discard();
        return moved.error();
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
