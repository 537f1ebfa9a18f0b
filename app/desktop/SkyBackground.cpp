#include "SkyBackground.h"

#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QGeometry>
#include <Qt3DRender/QDepthTest>
#include <Qt3DRender/QEffect>
#include <Qt3DRender/QFilterKey>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QGraphicsApiFilter>
#include <Qt3DRender/QMaterial>
#include <Qt3DRender/QParameter>
#include <Qt3DRender/QRenderPass>
#include <Qt3DRender/QShaderProgram>
#include <Qt3DRender/QTechnique>

#include <QVector3D>

namespace telar::desktop {

namespace {
const char* kVertexShader = R"(#version 150 core
in vec3 vertexPosition;
out float height;
void main() {
    height = vertexPosition.y * 0.5 + 0.5;
    gl_Position = vec4(vertexPosition.xy, 0.99999, 1.0);
}
)";
const char* kFragmentShader = R"(#version 150 core
uniform vec3 skyTop;
uniform vec3 skyBottom;
in float height;
out vec4 fragColor;
void main() {
    fragColor = vec4(mix(skyBottom, skyTop, height), 1.0);
}
)";

// The same for Qt 3D's RHI renderer (the default in Qt 6): Vulkan-style GLSL, custom
// uniforms in a block at binding 2 whose members Qt 3D fills from the QParameters by name.
const char* kRhiVertexShader = R"(#version 450 core
layout(location = 0) in vec3 vertexPosition;
layout(location = 0) out float height;
void main() {
    height = vertexPosition.y * 0.5 + 0.5;
    gl_Position = vec4(vertexPosition.xy, 0.99999, 1.0);
}
)";
const char* kRhiFragmentShader = R"(#version 450 core
layout(location = 0) in float height;
layout(location = 0) out vec4 fragColor;
layout(std140, binding = 2) uniform sky_uniforms {
    vec3 skyTop;
    vec3 skyBottom;
};
void main() {
    fragColor = vec4(mix(skyBottom, skyTop, height), 1.0);
}
)";

QVector3D toVector(const QColor& c) {
    return QVector3D(float(c.redF()), float(c.greenF()), float(c.blueF()));
}
} // namespace

SkyBackground::SkyBackground(Qt3DCore::QNode* parent) : Qt3DCore::QEntity(parent) {
    using Qt3DCore::QAttribute;
    auto* geometry = new Qt3DCore::QGeometry(this);
    const float quad[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, -1, 0, 1, 1, 0, -1, 1, 0};
    auto* buffer = new Qt3DCore::QBuffer(geometry);
    buffer->setData(QByteArray(reinterpret_cast<const char*>(quad), sizeof(quad)));
    auto* position = new QAttribute(geometry);
    position->setName(QAttribute::defaultPositionAttributeName());
    position->setAttributeType(QAttribute::VertexAttribute);
    position->setVertexBaseType(QAttribute::Float);
    position->setVertexSize(3);
    position->setBuffer(buffer);
    position->setByteStride(3 * sizeof(float));
    position->setCount(6);
    geometry->addAttribute(position);
    auto* renderer = new Qt3DRender::QGeometryRenderer(this);
    renderer->setGeometry(geometry);
    renderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::Triangles);
    renderer->setVertexCount(6);
    addComponent(renderer);

    auto* material = new Qt3DRender::QMaterial(this);
    auto* effect = new Qt3DRender::QEffect(material);
    auto addTechnique = [effect](Qt3DRender::QGraphicsApiFilter::Api api, int major, int minor,
                                 const char* vertex, const char* fragment) {
        auto* technique = new Qt3DRender::QTechnique(effect);
        technique->graphicsApiFilter()->setApi(api);
        if (api == Qt3DRender::QGraphicsApiFilter::OpenGL)
            technique->graphicsApiFilter()->setProfile(Qt3DRender::QGraphicsApiFilter::CoreProfile);
        technique->graphicsApiFilter()->setMajorVersion(major);
        technique->graphicsApiFilter()->setMinorVersion(minor);
        auto* key = new Qt3DRender::QFilterKey(technique);
        key->setName(QStringLiteral("renderingStyle")); // what QForwardRenderer selects
        key->setValue(QStringLiteral("forward"));
        technique->addFilterKey(key);
        auto* pass = new Qt3DRender::QRenderPass(technique);
        auto* program = new Qt3DRender::QShaderProgram(pass);
        program->setVertexShaderCode(vertex);
        program->setFragmentShaderCode(fragment);
        pass->setShaderProgram(program);
        auto* depth = new Qt3DRender::QDepthTest(pass);
        depth->setDepthFunction(Qt3DRender::QDepthTest::LessOrEqual);
        pass->addRenderState(depth);
        technique->addRenderPass(pass);
        effect->addTechnique(technique);
    };
    addTechnique(Qt3DRender::QGraphicsApiFilter::RHI, 1, 0, kRhiVertexShader, kRhiFragmentShader);
    addTechnique(Qt3DRender::QGraphicsApiFilter::OpenGL, 3, 2, kVertexShader, kFragmentShader);
    material->setEffect(effect);
    top_ = new Qt3DRender::QParameter(QStringLiteral("skyTop"), QVector3D(0.44f, 0.66f, 0.86f),
                                      material);
    bottom_ = new Qt3DRender::QParameter(QStringLiteral("skyBottom"),
                                         QVector3D(0.91f, 0.95f, 0.98f), material);
    material->addParameter(top_);
    material->addParameter(bottom_);
    addComponent(material);
}

void SkyBackground::setColors(const QColor& top, const QColor& bottom) {
    top_->setValue(toVector(top));
    bottom_->setValue(toVector(bottom));
}

} // namespace telar::desktop
