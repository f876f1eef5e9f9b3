# CPack: a Debian package that declares its Debian 12 runtime dependencies.
set(CPACK_PACKAGE_NAME crashspeed)
set(CPACK_PACKAGE_VENDOR "CrashSpeed developers")
set(CPACK_PACKAGE_CONTACT "CrashSpeed developers <dev@crashspeed.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Vehicle speed reconstruction for road traffic accidents")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE ${PROJECT_HOMEPAGE_URL})
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Vehicle speed reconstruction for road traffic accidents\n The pedestrian throw model of Batista (2008) and the 14 typical accident\n forms of GB/T 33195-2016, in a desktop application (English and Chinese)\n and a command-line tool, with case files and a PDF report.")
# The shared libraries are found by dpkg-shlibdeps; the Qt platform plugin and
# the CJK font are not linked, so they are named here.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins, fonts-wqy-microhei | fonts-noto-cjk, qt6-translations-l10n")
set(CPACK_STRIP_FILES ON)
include(CPack)
