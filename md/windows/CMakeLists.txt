# The windowed engine (md/windows/engine.hpp): instances compiled once.
target_sources(haff_md PRIVATE engine.cpp)
