# Desktop integration: the .desktop entry, the app icon (scalable SVG + a 256 px PNG for
# environments without SVG support) and the MIME type of .telar files.
if(TELAR_BUILD_APP)
    install(FILES telar.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications
            RENAME org.telar.Telar.desktop)
    install(FILES telar.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
    install(FILES telar-256.png DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/256x256/apps
            RENAME telar.png)
    install(FILES telar-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
            RENAME org.telar.Telar.xml)
endif()
