# Desktop integration: the .desktop file, AppStream metainfo, hicolor icons and
# man pages. The version comes from the CMake project version.
include(GNUInstallDirs)

set(CRASHSPEED_APP_ID org.crashspeed.CrashSpeed)
set(VERSION ${PROJECT_VERSION})
set(HOMEPAGE ${PROJECT_HOMEPAGE_URL})
configure_file(${CRASHSPEED_APP_ID}.metainfo.xml.in
               ${CMAKE_CURRENT_BINARY_DIR}/${CRASHSPEED_APP_ID}.metainfo.xml @ONLY)
foreach(page crashspeed.1 crashspeed-cli.1)
  configure_file(man/${page} ${CMAKE_CURRENT_BINARY_DIR}/man/${page} @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/man/${page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endforeach()

if(CRASHSPEED_BUILD_GUI)
  install(FILES ${CRASHSPEED_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${CRASHSPEED_APP_ID}.metainfo.xml
          DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  install(FILES icons/crashspeed.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  foreach(size 16 24 32 48 64 128 256)
    install(FILES icons/hicolor/${size}x${size}/crashspeed.png
            DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
  endforeach()
endif()
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)
