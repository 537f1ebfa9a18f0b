# Desktop integration: the .desktop entry, the app icon (scalable SVG + a 256 px PNG for
# environments without SVG support), the MIME types of .telar and .telarrec files, and the
# man pages (gzip -9n, as Debian installs them).
if(TELAR_BUILD_APP)
    install(FILES telar.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications
            RENAME org.telar.Telar.desktop)
    install(FILES telar.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
    install(FILES telar-256.png DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/256x256/apps
            RENAME telar.png)
    install(FILES telar-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
            RENAME org.telar.Telar.xml)
endif()

foreach(page telar-cli.1 telar.1)
    if(page STREQUAL "telar.1" AND NOT TELAR_BUILD_APP)
        continue()
    endif()
    set(gz ${CMAKE_CURRENT_BINARY_DIR}/${page}.gz)
    add_custom_command(OUTPUT ${gz}
        COMMAND sh -c "gzip -9n -c '${CMAKE_CURRENT_SOURCE_DIR}/man/${page}' > '${gz}'"
        DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/man/${page} VERBATIM)
    list(APPEND TELAR_MAN_PAGES ${gz})
endforeach()
add_custom_target(telar_man ALL DEPENDS ${TELAR_MAN_PAGES})
install(FILES ${TELAR_MAN_PAGES} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
