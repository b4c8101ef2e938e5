# Compiler flags shared by every ChiroTrack target, applied through chiro_warnings.
add_library(chiro_warnings INTERFACE)
target_compile_options(chiro_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion)
if(CHIRO_NATIVE AND EXISTS /proc/cpuinfo)
  # AVX2 + FMA only when this CPU has them (AVX-512 code paths of Eigen 3.4 trip
  # g++ 12 warnings and were not faster here).
  file(READ /proc/cpuinfo CHIRO_CPUINFO)
  if(CHIRO_CPUINFO MATCHES " avx2 " AND CHIRO_CPUINFO MATCHES " fma ")
    target_compile_options(chiro_warnings INTERFACE -mavx2 -mfma)
  endif()
endif()
if(CHIRO_WERROR)
  target_compile_options(chiro_warnings INTERFACE -Werror)
endif()
if(CHIRO_SANITIZE)
  # -O1: unoptimised Eigen under ASan ran the filter tests 300x slower than a
  # release build; -O1 keeps the assertions of a Debug build and the suite fast.
  # g++ 12 then warns falsely inside libstdc++'s std::regex / std::function
  # (maybe-uninitialized under ASan), which -Werror would turn into failures.
  target_compile_options(chiro_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined -O1 -Wno-maybe-uninitialized)
  target_link_options(chiro_warnings INTERFACE -fsanitize=address,undefined)
endif()
