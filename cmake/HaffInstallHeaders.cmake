# Run by `cmake --install` (cmake/HaffInstall.cmake): copies the public headers of md/, theory/ and
# validation/ to P/include/haff/, rewriting their includes of each other from "md/...",
# "theory/..." and "validation/..." to "haff/md/..." and so on, so that downstream code sees one
# prefix (#include <haff/md/run/ensemble.hpp>) and P/include alone on its include path.
# Inputs: HAFF_SOURCE (the source tree), HAFF_STAGE (a scratch folder in the build tree) and
# HAFF_INCLUDE_DESTINATION (absolute, below CMAKE_INSTALL_PREFIX).
file(REMOVE_RECURSE ${HAFF_STAGE})
foreach(folder md theory validation)
  file(GLOB_RECURSE headers RELATIVE ${HAFF_SOURCE} ${HAFF_SOURCE}/${folder}/*.hpp)
  foreach(header IN LISTS headers)
    file(READ ${HAFF_SOURCE}/${header} text)
    string(REGEX REPLACE "#include \"(md|theory|validation)/" "#include \"haff/\\1/" text "${text}")
    file(WRITE ${HAFF_STAGE}/${header} "${text}")
  endforeach()
endforeach()
file(INSTALL ${HAFF_STAGE}/ DESTINATION ${HAFF_INCLUDE_DESTINATION})
