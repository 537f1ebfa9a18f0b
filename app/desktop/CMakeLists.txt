# telar: the Qt Widgets + Qt3D desktop app. Everything but main.cpp lives in the static
# library telar_desktop so that tests/app can drive the same widgets.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets 3DCore 3DRender 3DExtras 3DLogic Charts)

file(GLOB TELAR_DESKTOP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM TELAR_DESKTOP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
file(GLOB TELAR_DESKTOP_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)

add_library(telar_desktop STATIC ${TELAR_DESKTOP_SOURCES} ${TELAR_DESKTOP_HEADERS})
set_target_properties(telar_desktop PROPERTIES AUTOMOC ON)
target_include_directories(telar_desktop PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(telar_desktop PUBLIC telar_core Qt6::Widgets Qt6::3DCore Qt6::3DRender
                                           Qt6::3DExtras Qt6::3DLogic Qt6::Charts)
target_compile_definitions(telar_desktop PUBLIC TELAR_VERSION_STRING="${PROJECT_VERSION}")
telar_target_defaults(telar_desktop)

add_executable(telar main.cpp)
target_link_libraries(telar PRIVATE telar_desktop)
# The window icon (the same SVG the .desktop file installs, plus a PNG rendering because
# Qt's SVG image plugin is optional).
qt_add_resources(telar telar_icons PREFIX /icons BASE ${PROJECT_SOURCE_DIR}/resources
                 FILES ${PROJECT_SOURCE_DIR}/resources/telar.svg
                       ${PROJECT_SOURCE_DIR}/resources/telar-256.png)
telar_target_defaults(telar)
install(TARGETS telar RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Translations (translations/*.ts), compiled and embedded under :/i18n (Language.cpp).
find_package(Qt6 REQUIRED COMPONENTS LinguistTools)
if(TELAR_TS_FILES)
    qt_add_translations(telar_desktop TS_FILES ${TELAR_TS_FILES} RESOURCE_PREFIX /i18n
                        LUPDATE_TARGET telar_lupdate LRELEASE_TARGET telar_lrelease)
    # The sources too: Language.cpp looks strings up by source text when the context
    # lupdate guessed differs from the one used at run time.
    qt_add_resources(telar_desktop telar_ts_sources PREFIX /i18n-sources
                     BASE ${PROJECT_SOURCE_DIR}/translations FILES ${TELAR_TS_FILES})
endif()
