# tie_add_library(<name> <sources>...): the static library tie_<name>, alias tie::<name> (the name
# it is exported under), with its public headers in <folder>/include (tie/<name>/...).
function(tie_add_library name)
  add_library(tie_${name} ${ARGN})
  add_library(tie::${name} ALIAS tie_${name})
  set_target_properties(tie_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME tie_${name})
  target_include_directories(tie_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
endfunction()
