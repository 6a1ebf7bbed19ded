# The headset engine must build for a headset: it may link only the standard library, Eigen,
# TBB, threads and small header-only libraries. This check runs at configure time and fails the
# build when a target in the headset part links anything else, directly or through its
# dependencies. A test (tests/engine/headset/HeadsetIncludesTest) also checks the sources.
set(PLUMB_HEADSET_ALLOWED_LINKS
    Eigen3::Eigen TBB::tbb Threads::Threads nlohmann_json::nlohmann_json nanoflann::nanoflann)

function(plumb_check_headset_target target)
  get_target_property(links ${target} LINK_LIBRARIES)
  if(NOT links)
    return()
  endif()
  foreach(lib IN LISTS links)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" lib "${lib}")
    if(lib MATCHES "^plumb_headset")
      plumb_check_headset_target(${lib})
    elseif(NOT lib IN_LIST PLUMB_HEADSET_ALLOWED_LINKS)
      message(FATAL_ERROR
        "Headset engine target '${target}' links '${lib}', which a headset cannot have. "
        "Only ${PLUMB_HEADSET_ALLOWED_LINKS} are allowed; move the code to engine/desktop.")
    endif()
  endforeach()
endfunction()
