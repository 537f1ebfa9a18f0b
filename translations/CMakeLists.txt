# The translations of Telar: one set of .ts files for the app, the core and every plugin
# (lupdate scans app/, core/ and plugins/; the plugins call QCoreApplication::translate or
# tr, and their strings are looked up through the app's translator at run time).
# Update: /usr/lib/qt6/bin/lupdate -no-obsolete app core plugins -ts translations/telar_es.ts translations/telar_en.ts
# The .qm files are built by qt_add_translations in app/desktop (embedded under :/i18n).
set(TELAR_TS_FILES ${CMAKE_CURRENT_SOURCE_DIR}/telar_es.ts ${CMAKE_CURRENT_SOURCE_DIR}/telar_en.ts
    PARENT_SCOPE)
