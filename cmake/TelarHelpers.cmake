# Shared compile settings for every Telar target.
function(telar_target_defaults target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                           -Wnon-virtual-dtor -Wno-missing-field-initializers)
endfunction()
