# One static library per stage (ARCHITECTURE.md), linked into the one `coif` executable.
# Data flows one way: a stage depends only on the stages above it.
add_subdirectory(core)
# add_subdirectory(cli)  # enabled once project and head land
