# The files haff ships besides its binary, in share/haff (app/commands/share_dir.hpp): the example
# configurations, the validation scenarios and the plotting scripts. `cmake --install` copies them
# to P/share/haff; the build tree gets the same layout in build/share/haff as symbolic links to
# the source, so that build/bin/haff finds them the same way as an installed one (BIN/../share/haff)
# and sees edits without a new build.
set(HAFF_SHARE_ENTRIES
    "configs|${CMAKE_SOURCE_DIR}/data/configs"
    "scenarios|${CMAKE_SOURCE_DIR}/validation/scenarios"
    "scripts/snapshot.py|${CMAKE_SOURCE_DIR}/paper/scripts/snapshot.py"
    "scripts/plot_report.py|${CMAKE_SOURCE_DIR}/validation/plots/plot_report.py")

include(GNUInstallDirs)
set(HAFF_INSTALL_SHAREDIR ${CMAKE_INSTALL_DATADIR}/haff)
foreach(entry IN LISTS HAFF_SHARE_ENTRIES)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 source)
  set(link ${CMAKE_BINARY_DIR}/share/haff/${name})
  get_filename_component(link_dir ${link} DIRECTORY)
  file(MAKE_DIRECTORY ${link_dir})
  file(CREATE_LINK ${source} ${link} SYMBOLIC)
  get_filename_component(install_dir ${HAFF_INSTALL_SHAREDIR}/${name} DIRECTORY)
  if(IS_DIRECTORY ${source})
    install(DIRECTORY ${source}/ DESTINATION ${HAFF_INSTALL_SHAREDIR}/${name} FILES_MATCHING PATTERN "*.toml")
  else()
    install(PROGRAMS ${source} DESTINATION ${install_dir})
  endif()
endforeach()
