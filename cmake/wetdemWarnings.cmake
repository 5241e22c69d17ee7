# Warning flags shared by every wetdem target (an INTERFACE target, never installed with the model).
# -Wsequence-point (GCC) and -Wunsequenced (Clang) catch part of the unsequenced-side-effect class of bugs
# (issue #21: random draws as constructor arguments); the rest is kept out by review (named locals).
add_library(wetdem_warnings INTERFACE)
target_compile_options(wetdem_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                                 -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual>
  $<$<CXX_COMPILER_ID:GNU>:-Wsequence-point>
  $<$<CXX_COMPILER_ID:Clang>:-Wunsequenced>
  $<$<AND:$<BOOL:${WETDEM_WERROR}>,$<CXX_COMPILER_ID:GNU,Clang>>:-Werror>)
