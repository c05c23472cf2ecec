# Observers and recorders are header-only templates; the registry is compiled once.
target_sources(haff_md_core PRIVATE registry.cpp)
