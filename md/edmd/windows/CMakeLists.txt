# The windowed engine (md/edmd/windows/engine.hpp): instances compiled once.
target_sources(haff_md_core PRIVATE engine.cpp)
