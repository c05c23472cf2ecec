# The event-driven engine: particle store, cells, calendar, prediction, the event loop, and the
# instantiations of the standard rule and thermostat combinations.
target_sources(haff_md_core PRIVATE cells.cpp engine.cpp)
haff_add_subdirectories()
