// GoogleTest main for widget tests: a QApplication must exist before any widget. Listing
// the tests (gtest_discover_tests) needs none, so that works without a display.
#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QTemporaryDir>

#include <cstring>
#include <memory>

int main(int argc, char** argv) {
    bool listing = false;
    for (int i = 1; i < argc; ++i)
        listing = listing || std::strcmp(argv[i], "--gtest_list_tests") == 0;
    ::testing::InitGoogleTest(&argc, argv);
    if (!qEnvironmentVariableIsSet("QT3D_RENDERER")) // as telar does (see Application.cpp)
        qputenv("QT3D_RENDERER", "opengl");
    // Recent files, geometry and dock layout of the tests never touch the user's settings.
    QTemporaryDir config;
    qputenv("XDG_CONFIG_HOME", QDir(config.path()).absolutePath().toLocal8Bit());
    QCoreApplication::setOrganizationName(QStringLiteral("TelarTests"));
    QCoreApplication::setApplicationName(QStringLiteral("telar-tests"));
    std::unique_ptr<QApplication> app;
    if (!listing)
        app = std::make_unique<QApplication>(argc, argv);
    return RUN_ALL_TESTS();
}
