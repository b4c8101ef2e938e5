# Compiler flags shared by every ChiroTrack target, applied through chiro_warnings.
add_library(chiro_warnings INTERFACE)
target_compile_options(chiro_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion)
if(CHIRO_WERROR)
  target_compile_options(chiro_warnings INTERFACE -Werror)
endif()
if(CHIRO_SANITIZE)
  target_compile_options(chiro_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(chiro_warnings INTERFACE -fsanitize=address,undefined)
endif()
