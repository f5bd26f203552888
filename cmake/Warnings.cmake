# pace_set_warnings(target): the project's warning flags, -Werror when PACE_WERROR is on.
add_library(pace_warnings INTERFACE)
target_compile_options(pace_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(PACE_WERROR)
  target_compile_options(pace_warnings INTERFACE -Werror)
endif()

if(PACE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
