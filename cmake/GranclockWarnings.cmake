# granclock_warnings(<target>): the project's warning set, applied to every target we own.
function(granclock_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
endfunction()
