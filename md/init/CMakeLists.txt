target_sources(haff_md_core PRIVATE initial_state.cpp placement.cpp velocities.cpp)
