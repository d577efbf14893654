# One interface target carries the project's warning and sanitizer flags.
add_library(skyleaf_warnings INTERFACE)
target_compile_options(skyleaf_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  $<$<BOOL:${SKYLEAF_WERROR}>:-Werror>)
if(SKYLEAF_SANITIZE)
  target_compile_options(skyleaf_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(skyleaf_warnings INTERFACE -fsanitize=address,undefined)
endif()
