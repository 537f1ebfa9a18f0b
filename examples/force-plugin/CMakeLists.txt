# A Telar force plugin built against the installed SDK (docs/plugin-sdk.md):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/usr && cmake --build build
#   TELAR_PLUGIN_PATH=$PWD/build/plugins telar-cli plugins
cmake_minimum_required(VERSION 3.19)
project(TelarVortexForce VERSION 1.0.0 LANGUAGES CXX)

find_package(Telar 0.1 REQUIRED)
find_package(Qt6 REQUIRED COMPONENTS Core)

telar_add_plugin(telar_example_vortex KIND force CLASS_NAME VortexForcePlugin
    SOURCES VortexForcePlugin.h VortexForcePlugin.cpp
    METADATA vortex.json)
