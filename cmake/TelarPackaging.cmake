# The Debian package: `cpack -G DEB` in the build folder makes telar_<version>_amd64.deb.
# Its Depends line is computed by dpkg-shlibdeps from the installed binaries and plugins,
# never written by hand; what is only needed at run time by some features is a Recommends.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME telar)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "Telar developers")
set(CPACK_PACKAGE_CONTACT "Telar developers <telar@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "author and simulate cloth scenes")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT) # telar_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# telar_core and telar_physics are private libraries of the package (lib/telar/).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS
    ${CMAKE_BINARY_DIR}/_CPack_Packages/Linux/DEB/${CPACK_PACKAGE_NAME}-${PROJECT_VERSION}-Linux/usr/${TELAR_LIB_INSTALL_DIR})
# ffmpeg: MP4 export; shared-mime-info and desktop-file-utils: the file manager opens .telar
# and .telarrec files with Telar; Mesa: the Qt3D viewport on machines without a GPU driver.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
    "ffmpeg, shared-mime-info, desktop-file-utils, libgl1-mesa-dri, fonts-dejavu-core")
# One package, the plugin SDK included (headers in /usr/include/telar, the CMake package in
# /usr/lib/cmake/Telar, the examples in /usr/share/doc/telar/examples): building a plugin
# also needs a compiler, CMake, Qt 6 Core's and Eigen's development files, suggested here.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS
    "blender, xvfb, xauth, cmake, g++, make, qt6-base-dev, libeigen3-dev")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "author and simulate cloth scenes\n Telar simulates cloth as a mass-spring grid (structural, bend and shear\n springs) under gravity, drag and wind, colliding with spheres and floors,\n with RK4, implicit Euler and XPBD solvers. Scenes and forces are plugins;\n scenes are edited in forms with undo, shown live in a 3D viewport, recorded,\n played back and exported as OBJ + PC2, PNG or MP4. telar-cli runs the same\n scenes headless. The plugin SDK (headers, a CMake package, examples) builds\n scene and force plugins of one's own.")
include(CPack)
