# Observers and recorders are header-only templates; the registry, the wave-vector shells and the
# FFTW mesh correlation are compiled once.
target_sources(haff_md_core PRIVATE registry.cpp wave_shells.cpp mesh_correlation.cpp)
target_link_libraries(haff_md_core PRIVATE FFTW3::fftw3)
