# One warning set for every target of the project. PLUMB_WARNINGS_AS_ERRORS (on in the `ci`
# preset) makes every warning an error, so that none lands.
option(PLUMB_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
function(plumb_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
  if(PLUMB_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
