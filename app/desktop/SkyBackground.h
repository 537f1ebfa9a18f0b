#pragma once
#include <Qt3DCore/QEntity>

#include <QColor>

namespace Qt3DRender {
class QParameter;
}

namespace telar::desktop {

/// A vertical sky gradient behind everything: one screen-filling quad at the far plane,
/// drawn by a two-line shader (OpenGL 3.2 core). The viewport also clears to the same
/// colours' midpoint, so a driver without the technique still shows a plausible sky.
class SkyBackground : public Qt3DCore::QEntity {
    Q_OBJECT
public:
    explicit SkyBackground(Qt3DCore::QNode* parent);
    void setColors(const QColor& top, const QColor& bottom);

private:
    Qt3DRender::QParameter* top_ = nullptr;
    Qt3DRender::QParameter* bottom_ = nullptr;
};

} // namespace telar::desktop
