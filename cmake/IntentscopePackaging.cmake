# The Debian package (docs/PACKAGING.md): CPack's DEB generator over the
# install rules, and the helpers that make what only the installed tree needs
# (man pages from the programs' own help, the launcher icon as PNGs).
# `make package` configures build/package with CMAKE_INSTALL_PREFIX=/usr and
# runs cpack there.
include(GNUInstallDirs)

# Debian's help2man and rsvg-convert (packaging/install-deps.sh). Without them
# the build still works, only without the man pages or the PNG icons;
# .ci/stage-30-package fails on a package that lacks them.
find_program(INTENTSCOPE_HELP2MAN help2man)
find_program(INTENTSCOPE_RSVG_CONVERT rsvg-convert)
find_program(INTENTSCOPE_GZIP gzip)

# intentscope_add_man_page(TARGET "one-line description" [SUBCOMMANDS])
# builds <target>.1.gz from `<target> --help` and `--version` whenever the
# program is rebuilt, and installs it into man1. SUBCOMMANDS adds the help
# of every (nested) subcommand (packaging/cli-subcommands-man.pl).
function(intentscope_add_man_page target description)
  cmake_parse_arguments(PARSE_ARGV 2 arg "SUBCOMMANDS" "" "")
  if(NOT INTENTSCOPE_HELP2MAN OR NOT INTENTSCOPE_GZIP)
    message(WARNING "help2man or gzip not found: no man page for ${target} (packaging/install-deps.sh installs them)")
    return()
  endif()
  set(page ${CMAKE_CURRENT_BINARY_DIR}/${target}.1.gz)
  set(script ${PROJECT_SOURCE_DIR}/packaging/man-page.sh)
  set(mode "")
  if(arg_SUBCOMMANDS)
    set(mode subcommands)
  endif()
  add_custom_command(OUTPUT ${page}
    COMMAND ${script} ${page} $<TARGET_FILE:${target}> ${description} ${mode}
    DEPENDS ${target} ${script} ${PROJECT_SOURCE_DIR}/packaging/cli-subcommands-man.pl
    COMMENT "Writing the man page of ${target} (help2man)"
    VERBATIM)
  add_custom_target(${target}_man_page ALL DEPENDS ${page})
  install(FILES ${page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endfunction()

# intentscope_add_icon_pngs(SVG NAME SIZE...) renders the SVG to
# hicolor/<size>x<size>/apps/<name>.png for each size and installs them:
# launchers and software centres that do not read SVG icons need the PNGs.
function(intentscope_add_icon_pngs svg name)
  if(NOT INTENTSCOPE_RSVG_CONVERT)
    message(WARNING "rsvg-convert not found: no PNG icons (packaging/install-deps.sh installs librsvg2-bin)")
    return()
  endif()
  set(pngs "")
  foreach(size IN LISTS ARGN)
    set(dir ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size})
    add_custom_command(OUTPUT ${dir}/${name}.png
      COMMAND ${CMAKE_COMMAND} -E make_directory ${dir}
      COMMAND ${INTENTSCOPE_RSVG_CONVERT} --width=${size} --height=${size} --output=${dir}/${name}.png ${svg}
      DEPENDS ${svg}
      COMMENT "Rendering the ${size} px icon"
      VERBATIM)
    list(APPEND pngs ${dir}/${name}.png)
    install(FILES ${dir}/${name}.png DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
  endforeach()
  add_custom_target(${name}_icon_pngs ALL DEPENDS ${pngs})
endfunction()

# /usr/share/doc/intentscope: the copyright file Debian policy requires, and
# the changelog lintian wants of a native package (a version without a Debian
# revision), gzipped with -n so that its bytes do not depend on the build time.
# The changelog is written from the project version, so that the version is
# said in one place only; its date honours SOURCE_DATE_EPOCH.
set(_doc_dir ${CMAKE_INSTALL_DATADIR}/doc/intentscope)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/copyright DESTINATION ${_doc_dir})
if(INTENTSCOPE_GZIP)
  string(TIMESTAMP _changelog_date "%a, %d %b %Y %H:%M:%S +0000" UTC)
  set(_changelog ${CMAKE_BINARY_DIR}/packaging/changelog)
  file(CONFIGURE OUTPUT ${_changelog} CONTENT
"intentscope (${PROJECT_VERSION}) unstable; urgency=medium

  * Intentscope ${PROJECT_VERSION}; what changed is in the project's git history.

 -- The Intentscope maintainers <maintainers@users.noreply.intentscope.example>  ${_changelog_date}
")
  add_custom_command(OUTPUT ${_changelog}.gz
    COMMAND sh -c "\"$0\" -9n < \"$1\" > \"$1.gz\"" ${INTENTSCOPE_GZIP} ${_changelog}
    DEPENDS ${_changelog}
    COMMENT "Compressing the Debian changelog"
    VERBATIM)
  add_custom_target(intentscope_changelog ALL DEPENDS ${_changelog}.gz)
  install(FILES ${_changelog}.gz DESTINATION ${_doc_dir})
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME intentscope)
set(CPACK_PACKAGE_VENDOR "The Intentscope maintainers")
set(CPACK_PACKAGE_CONTACT "The Intentscope maintainers <maintainers@users.noreply.intentscope.example>")
# CPACK_PACKAGE_VERSION defaults to PROJECT_VERSION: the one place.
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "intention estimation from gaze and hand motion")
set(CPACK_PACKAGE_DESCRIPTION
"Intentscope estimates what a teleoperator is about to do - pick an object or
place it at a location, with either hand - from natural eye gaze and hand
motion, early enough for a shared-control robot to assist.

The desktop tool (intentscope) replays recorded or simulated studies in 3D
with gaze rays and predicted hand paths, plots feature and log-likelihood
timelines, edits pick/place labels, retrains the intention models and shows
the evaluation (confusion matrices, F1, earliness). The command-line program
(intentscope-cli) runs the same engine in batch.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
# Directory modes in the package independent of the builder's umask.
set(CPACK_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS
    OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # intentscope_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# The libraries' packages come from dpkg-shlibdeps; listed here is only what
# the programs load or use without linking it.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
if(INTENTSCOPE_BUILD_GUI)
  # The 3D view's OpenGL 3.3 drivers (Mesa; also the software renderer used
  # without a GPU), Qt's own translated dialogs, and the CJK font the
  # Japanese interface is drawn with. Qt's xcb and offscreen platform plugins
  # are in libqt6gui6, which dpkg-shlibdeps finds.
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "libgl1-mesa-dri, qt6-translations-l10n, fonts-noto-cjk")
  # A native Wayland window; without it Qt runs through XWayland.
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-wayland")
endif()

# The programs find their data (share/intentscope/scenes) under the prefix
# they were configured with, so a package for /usr needs a tree configured
# for /usr; cpack in any other tree stops here instead of making a package
# whose programs look in the wrong place.
set(_cpack_check ${CMAKE_BINARY_DIR}/packaging/IntentscopeCPackCheck.cmake)
if(CMAKE_INSTALL_PREFIX STREQUAL CPACK_PACKAGING_INSTALL_PREFIX)
  file(CONFIGURE OUTPUT ${_cpack_check} CONTENT "")
else()
  file(CONFIGURE OUTPUT ${_cpack_check} CONTENT
"message(FATAL_ERROR \"this tree is configured for ${CMAKE_INSTALL_PREFIX}, the package installs into ${CPACK_PACKAGING_INSTALL_PREFIX}: use `make package` (build/package) or configure with -DCMAKE_INSTALL_PREFIX=${CPACK_PACKAGING_INSTALL_PREFIX}\")
")
endif()
set(CPACK_PROJECT_CONFIG_FILE ${_cpack_check})

include(CPack)
